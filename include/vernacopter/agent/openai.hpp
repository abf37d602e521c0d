#pragma once
/// \file
/// `openai_backend`: chat completions from any OpenAI-compatible server over HTTP(S), with
/// libcurl: `POST {base_url}/chat/completions`. The same code talks to OpenAI, Ollama
/// (`http://localhost:11434/v1`), llama.cpp's server (`http://localhost:8080/v1`) and vLLM
/// (`http://localhost:8000/v1`); local servers need no key.
///
///     agent::openai_config cfg = agent::openai_config::from_environment();  // OPENAI_BASE_URL,
///     OPENAI_API_KEY agent::openai_backend b(cfg); agent::chat_reply r =
///     b.chat(agent::purpose::planner, messages, {.model = "gpt-4o"});
///
/// Faults, each with its own result:
/// - every request has a connect timeout and a total timeout (`chat_options::timeout`);
/// - 429, 500, 502, 503, 504 and network errors (no connection, timeout, reset) are retried,
///   at most `max_tries` attempts in all, after an exponential backoff with jitter, or after
///   the server's `Retry-After` (seconds or an HTTP date) when it sends one; each retry is
///   logged (to `log`, standard error by default);
/// - other 4xx answers (400, 401, 403, 404, ...) are not retried: `backend_error` with the
///   server's own message and what to check (the key, the model name, the URL);
/// - a body that is not a chat completion: `backend_error` quoting its first 200 bytes.
/// The key is sent in the `Authorization` header only. The backend registers it (and any
/// user:password of the URL) with io::secrets, so that whatever writes through io/redact.hpp
/// (the tool's streams, transcripts) hides it even when a server echoes it back; its own
/// messages are redacted as they are made.
///
/// Link `vernacopter::http` (libcurl; or define VERNACOPTER_CURL_DLOPEN: curl_api.hpp).
/// Thread-safe: each call uses its own curl handle.

#include <curl/curl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>

#include <vernacopter/io/bounded_read.hpp>
#include <vernacopter/io/redact.hpp>
#include <vernacopter/milp/deadline.hpp>

#include "../io/json.hpp"
#include "backend.hpp"
#include "curl_api.hpp"

namespace vernacopter::agent {

struct openai_config {
  std::string base_url = "https://api.openai.com/v1";
  std::string api_key;  ///< empty: no Authorization header (local servers)
  int max_tries = 5;
  /// The first retry waits about this long (then twice as long each time, at most
  /// `max_backoff`), times a random factor in [0.5, 1.5) so that clients do not retry in step.
  double backoff = 1.0;
  double max_backoff = 30.0;
  /// A server's Retry-After is honoured up to this many seconds.
  double max_retry_after = 60.0;
  /// Connect timeout: at most this, and never more than the request's total timeout.
  double connect_timeout = 30.0;
  std::ostream* log = nullptr;  ///< retries are logged here; null: std::cerr

  /// OPENAI_BASE_URL (default https://api.openai.com/v1) and OPENAI_API_KEY (optional).
  static openai_config from_environment() {
    openai_config c;
    if (const char* u = std::getenv("OPENAI_BASE_URL"); u && *u) c.base_url = u;
    if (const char* k = std::getenv("OPENAI_API_KEY"); k && *k) c.api_key = k;
    return c;
  }
};

namespace detail {

/// libcurl loaded (curl_api.hpp) and initialised once; a backend_error if it cannot be loaded.
inline void curl_init_once() {
  try {
    static std::once_flag once;
    std::call_once(once, [] { curl().global_init(CURL_GLOBAL_DEFAULT); });
  } catch (const std::runtime_error& e) {
    throw backend_error(e.what());
  }
}

/// The first `n` bytes of `s`, made printable (control characters as spaces).
inline std::string quote_prefix(std::string_view s, std::size_t n = 200) {
  std::string out(s.substr(0, std::min(n, s.size())));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return "\"" + out + "\"" + (s.size() > n ? " (" + std::to_string(s.size()) + " bytes)" : "");
}

/// The most a reply may hold: a chat reply is never this large.
inline constexpr std::size_t max_reply_bytes = 16u << 20;

struct http_answer {
  CURLcode code = CURLE_OK;
  long status = 0;
  std::string body;
  bool too_large = false;  ///< the body passed max_reply_bytes (the transfer was stopped)
  std::string location;    ///< where a 3xx answer points, if it says
  std::string curl_error;
  std::optional<double> retry_after;  ///< seconds
};

inline std::optional<double> parse_retry_after(std::string_view v) {
  while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
  while (!v.empty() && (v.back() == ' ' || v.back() == '\r' || v.back() == '\n'))
    v.remove_suffix(1);
  if (v.empty()) return std::nullopt;
  if (std::all_of(v.begin(), v.end(), [](char c) { return (c >= '0' && c <= '9') || c == '.'; })) {
    try {
      return std::stod(std::string(v));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  const std::string date(v);
  const time_t when = detail::curl().getdate(date.c_str(), nullptr);
  if (when < 0) return std::nullopt;
  return std::max(0.0, std::difftime(when, std::time(nullptr)));
}

inline std::size_t on_body(char* data, std::size_t size, std::size_t n, void* user) {
  auto* a = static_cast<http_answer*>(user);
  if (a->body.size() + size * n > max_reply_bytes) {
    a->too_large = true;
    return 0;  // stops the transfer
  }
  a->body.append(data, size * n);
  return size * n;
}

inline std::size_t on_header(char* data, std::size_t size, std::size_t n, void* user) {
  auto* a = static_cast<http_answer*>(user);
  std::string_view line(data, size * n);
  constexpr std::string_view key = "retry-after:";
  if (line.size() > key.size()) {
    std::string head(line.substr(0, key.size()));
    for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (head == key) a->retry_after = parse_retry_after(line.substr(key.size()));
  }
  return size * n;
}

inline bool retryable_status(long s) {
  return s == 429 || s == 500 || s == 502 || s == 503 || s == 504;
}

inline bool retryable_curl(CURLcode c) {
  switch (c) {
    case CURLE_COULDNT_CONNECT:
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_RESOLVE_PROXY:
    case CURLE_OPERATION_TIMEDOUT:
    case CURLE_GOT_NOTHING:
    case CURLE_SEND_ERROR:
    case CURLE_RECV_ERROR:
    case CURLE_PARTIAL_FILE:
    case CURLE_SSL_CONNECT_ERROR:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM:
      return true;
    default:
      return false;
  }
}

/// The server's own error text from a JSON or plain body.
inline std::string server_message(const std::string& body) {
  try {
    const auto j = nlohmann::json::parse(body);
    if (j.is_object() && j.contains("error")) {
      const auto& e = j["error"];
      if (e.is_string()) return e.get<std::string>();
      if (e.is_object() && e.contains("message") && e["message"].is_string())
        return e["message"].get<std::string>();
    }
    if (j.is_object() && j.contains("message") && j["message"].is_string())
      return j["message"].get<std::string>();
  } catch (const nlohmann::json::exception&) {
  }
  return body.empty() ? "(empty body)" : quote_prefix(body, 300);
}

}  // namespace detail

class openai_backend : public backend {
 public:
  explicit openai_backend(openai_config c) : cfg_(std::move(c)) {
    io::secrets::global().add(cfg_.api_key);
    io::secrets::global().add_url(cfg_.base_url);
    while (!cfg_.base_url.empty() && cfg_.base_url.back() == '/') cfg_.base_url.pop_back();
    const std::string_view u = cfg_.base_url;
    if (!(u.starts_with("http://") || u.starts_with("https://")) || u.size() <= 8)
      throw backend_error("the base URL '" + redact(cfg_.base_url) +
                          "' is not an http:// or https:// URL (set --base-url or "
                          "OPENAI_BASE_URL, e.g. http://localhost:11434/v1 for Ollama)");
    if (cfg_.max_tries < 1) cfg_.max_tries = 1;
    detail::curl_init_once();
  }

  std::string name() const override { return std::string(to_string(backend_kind::openai)); }
  const std::string& base_url() const { return cfg_.base_url; }
  /// The base URL as it may be shown (no user:password).
  std::string display_url() const { return io::without_userinfo(cfg_.base_url); }

  /// The JSON body of a request (no key in it).
  static nlohmann::json request_body(const conversation& messages, const chat_options& o) {
    nlohmann::json body = {{"model", o.model}, {"temperature", o.temperature}};
    auto& ms = body["messages"] = nlohmann::json::array();
    for (const auto& m : messages)
      ms.push_back({{"role", std::string(to_string(m.role))}, {"content", m.content}});
    if (o.seed) body["seed"] = *o.seed;
    if (o.max_tokens) body["max_tokens"] = *o.max_tokens;
    return body;
  }

  chat_reply chat(purpose, const conversation& messages, const chat_options& o) override {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string url = cfg_.base_url + "/chat/completions";
    const std::string body = io::dump(request_body(messages, o));
    std::mt19937 rng(std::random_device{}());
    std::uniform_real_distribution<double> jitter(0.5, 1.5);
    std::string last_problem;
    for (int attempt = 1;; ++attempt) {
      const detail::http_answer a = post(url, body, o.timeout);
      std::string problem;
      bool retry = false;
      if (a.too_large) {
        throw backend_error("the reply from " + display_url() + " is larger than " +
                            io::size_text(detail::max_reply_bytes) +
                            ", the most a chat reply may hold; check that --base-url / "
                            "OPENAI_BASE_URL is a chat completions server");
      } else if (a.code != CURLE_OK) {
        retry = detail::retryable_curl(a.code);
        problem = a.code == CURLE_OPERATION_TIMEDOUT
                      ? "no reply within the timeout of " + seconds_text(o.timeout) + " s (" +
                            a.curl_error + ")"
                      : std::string(detail::curl().easy_strerror(a.code)) +
                            (a.curl_error.empty() ? "" : ": " + a.curl_error);
      } else if (a.status >= 200 && a.status < 300) {
        chat_reply r = read_completion(a.body, display_url());
        r.tries = attempt;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
      } else {
        retry = detail::retryable_status(a.status);
        problem = "HTTP " + std::to_string(a.status) + ": " + detail::server_message(a.body);
        if (!retry) throw backend_error(redact(client_error(a.status, problem, a.location, o)));
      }
      last_problem = redact(problem);
      if (!retry)
        throw backend_error("cannot reach the chat server at " + display_url() + ": " +
                            last_problem + "; check --base-url / OPENAI_BASE_URL");
      if (attempt >= cfg_.max_tries)
        throw backend_error("the chat server at " + display_url() + " failed " +
                            std::to_string(attempt) + (attempt == 1 ? " time" : " times") +
                            "; last: " + last_problem +
                            "; check that the server is running and reachable");
      double wait =
          std::min(cfg_.max_backoff, cfg_.backoff * std::pow(2.0, attempt - 1)) * jitter(rng);
      if (a.retry_after) wait = std::min(cfg_.max_retry_after, *a.retry_after);
      log() << "vernacopter: openai: try " << attempt << " of " << cfg_.max_tries << " failed ("
            << last_problem << "); retrying in " << seconds_text(wait) << " s"
            << (a.retry_after ? " (Retry-After)" : "") << '\n';
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
  }

  /// `text` with the key and any URL password replaced (io::secrets).
  static std::string redact(std::string_view text) { return io::secrets::global().redact(text); }

 private:
  std::ostream& log() const { return cfg_.log ? *cfg_.log : std::cerr; }

  static std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", s);
    return buf;
  }

  std::string client_error(long status, const std::string& problem, const std::string& location,
                           const chat_options& o) const {
    if (status >= 300 && status < 400)
      return "the chat server at " + display_url() + " redirected the request (HTTP " +
             std::to_string(status) + ")" +
             (location.empty() ? std::string(" without saying where")
                               : " to " + io::without_userinfo(location)) +
             "; redirects are not followed (the key would go along): check the base URL "
             "(--base-url / OPENAI_BASE_URL" +
             (location.empty() ? std::string(")") : "; perhaps the address it redirects to)");
    std::string hint;
    switch (status) {
      case 401:
        hint = cfg_.api_key.empty() ? "the server wants a key: set OPENAI_API_KEY"
                                    : "check OPENAI_API_KEY (the key was refused)";
        break;
      case 403:
        hint = "check that the key may use the model '" + o.model + "'";
        break;
      case 404:
        hint = "check the model name (--model " + o.model + ") and the base URL (" + display_url() +
               "; OpenAI-compatible servers serve it under /v1)";
        break;
      default:
        hint = "check the model name (--model " + o.model + ") and the options";
    }
    return "the chat server at " + display_url() + " refused the request: " + problem + "; " + hint;
  }

  chat_reply read_completion(const std::string& body, const std::string& where) const {
    auto bad = [&](const std::string& why) {
      return backend_error(redact("the reply from " + where + " is not a chat completion (" + why +
                                  "); its first 200 bytes: " + detail::quote_prefix(body)));
    };
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(body);
    } catch (const nlohmann::json::exception&) {
      throw bad("not JSON");
    }
    if (!j.is_object() || !j.contains("choices") || !j["choices"].is_array() ||
        j["choices"].empty())
      throw bad("no choices");
    const auto& c = j["choices"][0];
    if (!c.is_object() || !c.contains("message") || !c["message"].is_object() ||
        !c["message"].contains("content") || !c["message"]["content"].is_string())
      throw bad("no choices[0].message.content text");
    chat_reply r;
    r.text = c["message"]["content"].get<std::string>();
    if (j.contains("usage") && j["usage"].is_object()) {
      const auto& u = j["usage"];
      if (u.contains("prompt_tokens") && u["prompt_tokens"].is_number_integer())
        r.prompt_tokens = u["prompt_tokens"].get<long>();
      if (u.contains("completion_tokens") && u["completion_tokens"].is_number_integer())
        r.completion_tokens = u["completion_tokens"].get<long>();
    }
    return r;
  }

  detail::http_answer post(const std::string& url, const std::string& body, double timeout) const {
    const detail::curl_api& c = detail::curl();
    detail::http_answer a;
    CURL* h = c.easy_init();
    if (!h) {
      a.code = CURLE_FAILED_INIT;
      return a;
    }
    char err[CURL_ERROR_SIZE] = {0};
    curl_slist* headers = nullptr;
    headers = c.slist_append(headers, "Content-Type: application/json");
    headers = c.slist_append(headers, "Accept: application/json");
    std::string auth;
    if (!cfg_.api_key.empty()) {
      auth = "Authorization: Bearer " + cfg_.api_key;
      headers = c.slist_append(headers, auth.c_str());
    }
    // 1e9 s or more (or inf) is no limit, as for the planner: curl's 0.
    const long total_ms =
        timeout >= milp::no_time_limit_seconds ? 0L : std::max(1L, std::lround(timeout * 1000));
    const long connect_ms = std::max(1L, std::lround(cfg_.connect_timeout * 1000));
    c.easy_setopt(h, CURLOPT_URL, url.c_str());
    c.easy_setopt(h, CURLOPT_HTTPHEADER, headers);
    c.easy_setopt(h, CURLOPT_POST, 1L);
    c.easy_setopt(h, CURLOPT_POSTFIELDS, body.c_str());
    c.easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
    c.easy_setopt(h, CURLOPT_WRITEFUNCTION, detail::on_body);
    c.easy_setopt(h, CURLOPT_WRITEDATA, &a);
    c.easy_setopt(h, CURLOPT_HEADERFUNCTION, detail::on_header);
    c.easy_setopt(h, CURLOPT_HEADERDATA, &a);
    c.easy_setopt(h, CURLOPT_TIMEOUT_MS, total_ms);
    c.easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS,
                  total_ms == 0 ? connect_ms : std::min(total_ms, connect_ms));
    c.easy_setopt(h, CURLOPT_NOSIGNAL, 1L);  // timeouts without signals: safe in threads
    c.easy_setopt(h, CURLOPT_ERRORBUFFER, err);
    c.easy_setopt(h, CURLOPT_USERAGENT, "vernacopter/0.1");
    c.easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");  // whatever libcurl can decode
    a.code = c.easy_perform(h);
    c.easy_getinfo(h, CURLINFO_RESPONSE_CODE, &a.status);
    if (char* where = nullptr; a.status >= 300 && a.status < 400 &&
                               c.easy_getinfo(h, CURLINFO_REDIRECT_URL, &where) == CURLE_OK &&
                               where)
      a.location = where;
    a.curl_error = err;
    c.slist_free_all(headers);
    c.easy_cleanup(h);
    // An interrupted transfer's partial Retry-After or body must not be mistaken for an answer.
    if (a.code != CURLE_OK) a.retry_after.reset();
    return a;
  }

  openai_config cfg_;
};

}  // namespace vernacopter::agent

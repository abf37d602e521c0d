#pragma once
/// \file
/// The libcurl calls of the HTTP backend (openai.hpp), through one table. By default the
/// table holds the linked functions. With VERNACOPTER_CURL_DLOPEN defined, libcurl is opened
/// (dlopen) at the first backend made, so that a process that never talks to a server does
/// not load it: the CLI's `solve` of a small spec, where libcurl's 30 libraries took half of
/// the process's start (issue 29). Such a target needs libcurl's headers and `dl`, not
/// libcurl itself (the CLI's CMakeLists.txt).

#include <curl/curl.h>

#include <ctime>
#include <stdexcept>
#include <string>
#include <type_traits>

#ifdef VERNACOPTER_CURL_DLOPEN
#include <dlfcn.h>
#endif

namespace vernacopter::agent::detail {

struct curl_api {
  CURLcode (*global_init)(long);
  time_t (*getdate)(const char*, const time_t*);
  const char* (*easy_strerror)(CURLcode);
  CURL* (*easy_init)();
  CURLcode (*easy_setopt)(CURL*, CURLoption, ...);
  CURLcode (*easy_perform)(CURL*);
  CURLcode (*easy_getinfo)(CURL*, CURLINFO, ...);
  void (*easy_cleanup)(CURL*);
  curl_slist* (*slist_append)(curl_slist*, const char*);
  void (*slist_free_all)(curl_slist*);
};

#ifdef VERNACOPTER_CURL_DLOPEN
/// The table from libcurl.so.4 (opened once, never closed); throws std::runtime_error naming
/// what is missing.
inline curl_api load_curl() {
  void* lib = dlopen("libcurl.so.4", RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    const char* e = dlerror();
    throw std::runtime_error(std::string("the HTTP backend needs libcurl (libcurl.so.4): ") +
                             (e ? e : "not found"));
  }
  curl_api a{};
  auto get = [lib](auto& f, const char* name) {
    void* p = dlsym(lib, name);
    if (!p) throw std::runtime_error(std::string("libcurl.so.4 has no ") + name);
    f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(p);
  };
  get(a.global_init, "curl_global_init");
  get(a.getdate, "curl_getdate");
  get(a.easy_strerror, "curl_easy_strerror");
  get(a.easy_init, "curl_easy_init");
  get(a.easy_setopt, "curl_easy_setopt");
  get(a.easy_perform, "curl_easy_perform");
  get(a.easy_getinfo, "curl_easy_getinfo");
  get(a.easy_cleanup, "curl_easy_cleanup");
  get(a.slist_append, "curl_slist_append");
  get(a.slist_free_all, "curl_slist_free_all");
  return a;
}
#endif

/// The table, loaded on the first call (thread-safe); throws as load_curl() does, again on
/// each call while libcurl cannot be loaded.
inline const curl_api& curl() {
#ifdef VERNACOPTER_CURL_DLOPEN
  static const curl_api a = load_curl();
#else
  // The macros of curl/curl.h (type checks) wrap easy_setopt and easy_getinfo: the functions.
  static const curl_api a{&curl_global_init,    &curl_getdate,       &(curl_easy_strerror),
                          &curl_easy_init,      &(curl_easy_setopt), &curl_easy_perform,
                          &(curl_easy_getinfo), &curl_easy_cleanup,  &curl_slist_append,
                          &curl_slist_free_all};
#endif
  return a;
}

}  // namespace vernacopter::agent::detail

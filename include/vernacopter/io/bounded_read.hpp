#pragma once
/// \file
/// Reading input with a size bound: at most `limit` + 1 bytes are ever read, so `/dev/zero` or a
/// 200 MB file costs no more memory than the limit, and one byte over is refused.
///
///     std::string text = io::read_bounded_file(path, 1 << 20, "scenario file");
///
/// The limits in use: specifications and chat replies (`check`/`solve` SPEC, `-`, `--reply`)
/// 64 KiB, the parser's parse_options::max_length; scenario files 1 MiB
/// (mission::max_scenario_bytes); prompt files 1 MiB (agent::max_prompt_bytes); model files for
/// `vernacopter milp` 128 MiB (milp::max_model_file_bytes); lines of transcripts and trial
/// records 32 MiB (agent::transcript_limits), of a conversation 64 KiB.
///
/// Errors say what happened: a directory, a file that does not exist or cannot be opened (the
/// system's reason: "Too many levels of symbolic links" for a loop), a read error, or a size
/// over the limit. Only regular files are opened (open_regular_file, the one place that
/// decides): a FIFO would block the open forever and a device such as /dev/zero never ends, so
/// both are refused by name; standard input has its own readers (read_bounded, read_line).
///
///     std::ifstream in = io::open_regular_file(path, "transcript file");
///     std::string line;
///     while (io::read_line(in, line, 16 << 20) == io::line_end::newline) ...

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace vernacopter::io {

/// Input that cannot be read or is over its bound; what() is the whole message.
class read_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "64 KiB", "1 MiB", "1000 bytes".
inline std::string size_text(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

/// At most `limit` bytes of `in` (to its end); nullopt when there are more. Throws read_error
/// when the stream fails (a directory opened as a file, an I/O error).
inline std::optional<std::string> read_bounded(std::istream& in, std::size_t limit) {
  std::string out;
  char buf[1 << 14];
  while (out.size() <= limit) {
    const std::size_t want = std::min(sizeof buf, limit + 1 - out.size());
    in.read(buf, static_cast<std::streamsize>(want));
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw read_error("read error");
    if (in.eof()) break;
    if (in.fail()) throw read_error("read error");
  }
  if (out.size() > limit) return std::nullopt;
  return out;
}

/// `p` opened for reading, if it is a regular file; `what` ("scenario file") names it in
/// errors, which start with the path. The type is checked before the open: opening a FIFO
/// blocks until a writer comes.
inline std::ifstream open_regular_file(const std::filesystem::path& p, std::string_view what) {
  const std::string name = p.string();
  std::error_code ec;
  const auto st = std::filesystem::status(p, ec);
  if (ec && st.type() != std::filesystem::file_type::not_found)
    throw read_error(name + ": cannot open the " + std::string(what) + ": " + ec.message());
  if (st.type() == std::filesystem::file_type::not_found)
    throw read_error(name + ": no such " + std::string(what));
  if (st.type() == std::filesystem::file_type::directory)
    throw read_error(name + ": is a directory, not a " + std::string(what));
  if (st.type() != std::filesystem::file_type::regular)
    throw read_error(name + ": is not a regular file (a pipe, a device or a socket), not a " +
                     std::string(what));
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw read_error(name + ": cannot open the " + std::string(what) +
                     (err ? std::string(": ") + std::strerror(err) : std::string()));
  }
  return in;
}

/// The whole file `p`, of at most `limit` bytes; `what` ("scenario file") names it in errors,
/// which start with the path.
inline std::string read_bounded_file(const std::filesystem::path& p, std::size_t limit,
                                     std::string_view what) {
  const std::string name = p.string();
  std::ifstream in = open_regular_file(p, what);
  std::optional<std::string> text;
  try {
    in.exceptions(std::ios::goodbit);
    text = read_bounded(in, limit);
  } catch (const read_error& e) {
    throw read_error(name + ": cannot read the " + std::string(what) + ": " + e.what());
  }
  if (!text)
    throw read_error(name + ": the " + std::string(what) + " is larger than the limit of " +
                     size_text(limit));
  return std::move(*text);
}

/// How read_line ended.
enum class line_end {
  newline,   ///< a whole line, its '\n' consumed (not stored)
  end,       ///< the last line of the input, without a newline (possibly cut short)
  none,      ///< no input left
  too_long,  ///< more than `limit` bytes before the newline: `line` holds the first `limit`
};

/// The next line of `in` into `line`, reading no more than `limit` + 1 of its bytes.
inline line_end read_line(std::istream& in, std::string& line, std::size_t limit) {
  line.clear();
  std::streambuf* sb = in.rdbuf();
  if (!sb) return line_end::none;
  using traits = std::char_traits<char>;
  for (;;) {
    const traits::int_type c = sb->sbumpc();
    if (traits::eq_int_type(c, traits::eof())) {
      in.setstate(std::ios::eofbit);
      return line.empty() ? line_end::none : line_end::end;
    }
    if (traits::to_char_type(c) == '\n') return line_end::newline;
    if (line.size() == limit) return line_end::too_long;
    line.push_back(traits::to_char_type(c));
  }
}

}  // namespace vernacopter::io

#pragma once
/// \file
/// The scripts and styles of the pages the library writes (the flight viewer, the evaluation
/// report): the files of share/vernacopter/pages/, the only copy in the tree, edited and linted
/// as what they are (ctest `page_assets`). `page("flight.js")` gives one.
///
/// A page cannot fetch its script from wherever the library sits, so the text goes into the
/// page. Where it comes from:
/// - a CMake build (the targets, in the build tree or installed) embeds the files: it generates
///   `vernacopter/viz/page_assets_embedded.hpp` into its include directory
///   (cmake/vernacopterPages.cmake), and this header takes it when it is there;
/// - otherwise (a plain `-I include` from a checkout) the files are read once, at run time,
///   from `$VERNACOPTER_PAGES_DIR`, else from `share/vernacopter/pages` beside the `include/`
///   this header is in (the path the compiler gave it: `__FILE__`); a missing file is a
///   std::runtime_error naming the path it tried.

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>

#include "../io/bounded_read.hpp"

#if __has_include(<vernacopter/viz/page_assets_embedded.hpp>)
#include <vernacopter/viz/page_assets_embedded.hpp>
#define VERNACOPTER_PAGES_EMBEDDED 1
#endif

namespace vernacopter::viz::pages {

namespace detail {

/// Where the page files are read from when they are not embedded.
inline std::filesystem::path files_dir() {
  if (const char* d = std::getenv("VERNACOPTER_PAGES_DIR"); d && *d) return d;
  // include/vernacopter/viz/page_assets.hpp → share/vernacopter/pages (normal: the includer
  // may have named it include/vernacopter/eval/../viz/page_assets.hpp)
  const std::filesystem::path here = std::filesystem::path(__FILE__).lexically_normal();
  return here.parent_path().parent_path().parent_path().parent_path() / "share" / "vernacopter" /
         "pages";
}

/// The text of the page file `name` in `dir`; std::runtime_error naming the path when it cannot
/// be read.
inline std::string read_file(const std::filesystem::path& dir, std::string_view name) {
  const std::filesystem::path file = dir / name;
  try {
    return io::read_bounded_file(file.string(), std::size_t{1} << 20, "page file");
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) +
                             " (the pages' scripts and styles: set VERNACOPTER_PAGES_DIR to a "
                             "share/vernacopter/pages directory, or build with CMake, which "
                             "embeds them)");
  }
}

}  // namespace detail

/// The text of share/vernacopter/pages/`name` ("flight.js", "report.css").
inline std::string_view page(std::string_view name) {
#ifdef VERNACOPTER_PAGES_EMBEDDED
  for (const auto& [file, text] : detail::embedded)
    if (file == name) return text;
  throw std::logic_error("no page file " + std::string(name) + " is embedded");
#else
  static std::mutex m;
  static std::map<std::string, std::string, std::less<>> read;  // each file once
  const std::lock_guard<std::mutex> lock(m);
  auto it = read.find(name);
  if (it == read.end())
    it = read.emplace(std::string(name), detail::read_file(detail::files_dir(), name)).first;
  return it->second;
#endif
}

}  // namespace vernacopter::viz::pages

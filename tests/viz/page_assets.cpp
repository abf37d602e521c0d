// The pages' scripts and styles (viz/page_assets.hpp): what a page gets is the file of
// share/vernacopter/pages/ byte for byte, embedded (this CMake build) or read at run time
// (a plain -I include build), and a missing file names the path it was looked for at.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <boost/test/unit_test.hpp>

#include <vernacopter/viz/page_assets.hpp>

namespace viz_page_assets_test {

namespace fs = std::filesystem;
namespace pages = vernacopter::viz::pages;

const fs::path share_pages =
    fs::path(VERNACOPTER_TEST_DATA_DIR) / ".." / ".." / "share" / "vernacopter" / "pages";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

BOOST_AUTO_TEST_SUITE(viz_page_assets)

BOOST_AUTO_TEST_CASE(every_page_file_is_given_as_it_is) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(share_pages)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".js" && ext != ".css") continue;
    const std::string name = e.path().filename().string();
    const std::string want = slurp(e.path());
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST(!want.empty());
      BOOST_TEST(std::string(pages::page(name)) == want);               // embedded here (CMake)
      BOOST_TEST(pages::detail::read_file(share_pages, name) == want);  // the run-time reader
    }
    ++files;
  }
  BOOST_TEST(files == 4);  // flight.js, flight.css, report.js, report.css
}

BOOST_AUTO_TEST_CASE(the_run_time_reader_finds_share_beside_include_and_names_what_is_missing) {
  // Without VERNACOPTER_PAGES_DIR: share/vernacopter/pages next to this checkout's include/.
  ::unsetenv("VERNACOPTER_PAGES_DIR");
  BOOST_TEST(fs::equivalent(pages::detail::files_dir(), share_pages));
  ::setenv("VERNACOPTER_PAGES_DIR", "/nonexistent/pages", 1);
  BOOST_TEST(pages::detail::files_dir() == fs::path("/nonexistent/pages"));
  ::unsetenv("VERNACOPTER_PAGES_DIR");
  try {
    (void)pages::detail::read_file("/nonexistent/pages", "flight.js");
    BOOST_FAIL("a missing page file was read");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("/nonexistent/pages/flight.js") != std::string::npos);
    BOOST_TEST(what.find("VERNACOPTER_PAGES_DIR") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace viz_page_assets_test

// text/table.hpp: one table as data, rendered to Markdown and HTML by hand-written expectation.
#include <vernacopter/text/table.hpp>

#include <boost/test/unit_test.hpp>

#include <string>

namespace text_table_test {

namespace text = vernacopter::text;

BOOST_AUTO_TEST_SUITE(text_table)

const text::table example{"scene <1>",
                          {"approach", "trials", "paper"},
                          {false, true, true},
                          {{"a & b", "3", "1/2"}, {"c", "not run"}}};

BOOST_AUTO_TEST_CASE(markdown_has_the_heading_the_alignment_and_empty_cells_short) {
  BOOST_TEST(text::markdown({example, text::table{"", {"x"}, {}, {{"1"}}}}) ==
             "### scene <1>\n\n"
             "| approach | trials | paper |\n"
             "|---|---:|---:|\n"
             "| a & b | 3 | 1/2 |\n"
             "| c | not run | |\n"
             "\n"
             "| x |\n"
             "|---|\n"
             "| 1 |\n"
             "\n");
}

BOOST_AUTO_TEST_CASE(html_escapes_every_cell_and_fills_short_rows) {
  BOOST_TEST(text::html({example}) ==
             "<h2>scene &lt;1&gt;</h2>\n<table>\n"
             "<tr><th>approach</th><th>trials</th><th>paper</th></tr>\n"
             "<tr><td>a &amp; b</td><td>3</td><td>1/2</td></tr>\n"
             "<tr><td>c</td><td>not run</td><td></td></tr>\n"
             "</table>\n");
}

BOOST_AUTO_TEST_CASE(no_tables_render_as_nothing) {
  BOOST_TEST(text::markdown({}).empty());
  BOOST_TEST(text::html({}).empty());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace text_table_test

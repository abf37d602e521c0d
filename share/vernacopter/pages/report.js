// The evaluation report's page (include/vernacopter/eval/report_html.hpp): marks <body> with
// what the browser actually drew, for the headless browser test.
"use strict";
(function () {
  var svgs = document.querySelectorAll("figure > svg");
  var drawn = 0;
  svgs.forEach(function (s) {
    var b = s.getBBox();
    if (b.width > 0 && b.height > 0) drawn++;
  });
  var d = document.body.dataset;
  d.svgs = svgs.length;
  d.drawn = drawn;
  d.tables = document.querySelectorAll("table").length;
  d.ready = "1";
})();

// The offline translator against its whole test set (tests/data/translate/commands.tsv): every
// command is translated and compared with its intended specification by robustness signs on
// random paths and by the planner (a plan of each must satisfy the other). Prints one line
// per command and the right / wrong / refused figures of benchmarks/README.md.
//
//   bench_translate_check [--no-plan] [--paths N] [--time-limit S] [--only SUBSTRING] [--set F.tsv]
//
// Its own main (not a Google Benchmark): the glob of benchmarks/CMakeLists.txt also links
// benchmark_main, whose main is then not pulled from the static library.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "../tests/agent/translate_set.hpp"

namespace tr = vernacopter::translate;
namespace plan = vernacopter::plan;
namespace ts = translate_set;
namespace stl = vernacopter::stl;

int main(int argc, char** argv) {
  bool do_plan = true;
  int paths = 500;
  double time_limit = 60;
  std::string only, set;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-plan")
      do_plan = false;
    else if (a == "--paths" && i + 1 < argc)
      paths = std::atoi(argv[++i]);
    else if (a == "--time-limit" && i + 1 < argc)
      time_limit = std::atof(argv[++i]);
    else if (a == "--set" && i + 1 < argc)
      set = argv[++i];
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else {
      std::cerr << "usage: bench_translate_check [--no-plan] [--paths N] [--time-limit S] "
                   "[--only SUBSTRING] [--set FILE.tsv]\n";
      return 2;
    }
  }
  const std::filesystem::path root = std::filesystem::path(__FILE__).parent_path().parent_path();
  const auto rows = ts::load(set.empty() ? root / "tests/data/translate/commands.tsv"
                                         : std::filesystem::path(set));
  const auto scenes = ts::scenarios(root / "share/scenarios");
  std::map<std::string, std::vector<Eigen::MatrixXd>> random;
  for (const auto& [name, s] : scenes) random[name] = ts::random_paths(s, paths, 12345);

  plan::options po;
  po.time_limit = time_limit;
  po.first_plan_only = true;
  po.diagnose = false;

  int right = 0, wrong = 0, refused_right = 0, refused_wrong = 0, unplanned = 0, total = 0;
  for (const auto& r : rows) {
    if (!only.empty() && r.command.find(only) == std::string::npos) continue;
    ++total;
    const auto& s = scenes.at(r.scenario);
    const tr::translation t = tr::translate(r.command, s);
    std::string verdict, detail;
    if (r.refuse()) {
      if (t.refused) {
        ++refused_right;
        verdict = "refused (right)";
      } else {
        ++refused_wrong;
        verdict = "WRONG: translated what should be refused";
        detail = t.spec_text;
      }
    } else if (t.refused) {
      ++refused_wrong;
      verdict = "refused (should translate)";
      detail = t.reason.substr(0, t.reason.find(" Phrasings"));
    } else {
      const stl::formula want = ts::intended(r, s);
      const int bad = ts::disagreements(want, *t.spec, s, random.at(r.scenario), r.intended,
                                        t.spec_text, static_cast<unsigned>(r.line));
      bool ok = bad == 0;
      detail = t.spec_text;
      if (!ok) detail += "  [" + std::to_string(bad) + " random paths disagree]";
      if (ok && do_plan) {
        const auto c = ts::cross_check(s, want, *t.spec, po);
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "  [plans: intended %s %.2f s rho' %.3g; translation %s %.2f s rho' %.3g]",
                      std::string(plan::to_string(c.status_intended)).c_str(), c.seconds_intended,
                      c.rho_of_intended_plan,
                      std::string(plan::to_string(c.status_translation)).c_str(),
                      c.seconds_translation, c.rho_of_translation_plan);
        detail += buf;
        // A plan that exists must satisfy the other spec; a side that found no plan within
        // the limit leaves that direction to the random paths.
        if ((c.planned_intended && !c.intended_plan_ok) ||
            (c.planned_translation && !c.translation_plan_ok))
          ok = false;
        else if (!c.planned_intended || !c.planned_translation)
          ++unplanned;
      }
      if (ok) {
        ++right;
        verdict = "right";
      } else {
        ++wrong;
        verdict = "WRONG";
      }
    }
    std::cout << r.scenario << ":" << r.line << "  " << verdict << "  \"" << r.command << "\"\n";
    if (!detail.empty()) std::cout << "    " << detail << "\n";
  }
  std::cout << "\ncommands: " << total << "\n"
            << "translated and right: " << right << "\n"
            << "  of which not cross-checked both ways (a spec without a plan within the limit; "
               "random paths only for that direction): "
            << unplanned << "\n"
            << "translated and wrong: " << wrong << "\n"
            << "refused, as intended: " << refused_right << "\n"
            << "refused or translated against the intended outcome: " << refused_wrong << "\n"
            << "random paths per scene: " << paths
            << (do_plan ? ", planner cross-check on" : ", no planner") << "\n";
  return wrong == 0 && refused_wrong == 0 ? 0 : 1;
}

// The bundled solver against two independent ones: random small MILPs and LPs are written as
// (portable) MPS, solved by cbc and glpsol, and our status and objective must match theirs.
#include <boost/test/unit_test.hpp>

#include <cstdint>
#include <future>
#include <string>

#include <vernacopter/milp/mps.hpp>
#include <vernacopter/milp/solve.hpp>

#include "oracle_support.hpp"
#include "random_models.hpp"

namespace milp_oracle_test {

using namespace vernacopter::milp;
namespace t = vernacopter::test;

namespace {

struct tally {
  int compared = 0, skipped = 0;
};

/// The oracles' common answer on `m`, in the sense of `m` (the portable file is a minimisation
/// of the negated objective when `m` maximises); nullopt when they disagree or cannot answer.
std::optional<t::oracle_answer> consensus(const model& m, const t::fs::path& cbc,
                                          const t::fs::path& glpsol, const t::scratch_dir& dir,
                                          std::uint64_t seed) {
  auto file = t::write_model(m, dir, "m.mps", true);
  // The two programs run side by side: most of their time is process start-up.
  auto glp = std::async(std::launch::async, [&] { return t::run_glpsol(glpsol, file); });
  auto c = t::run_cbc(cbc, file);
  auto g = glp.get();
  const bool agree = c.status == g.status && c.status != "other" &&
                     (c.status != "optimal" || t::same_objective(c.objective, g.objective));
  if (!agree) {
    BOOST_TEST_MESSAGE("seed " << seed << ": cbc says " << c.status << " " << c.objective
                               << ", glpsol says " << g.status << " " << g.objective
                               << "; instance skipped");
    return std::nullopt;
  }
  // Both report an unbounded relaxation as unbounded; for a MILP that is only true when an
  // integer point exists. Ask cbc about feasibility alone.
  if (c.status == "unbounded" && m.num_integer() > 0) {
    model f = m;
    for (int j = 0; j < f.num_variables(); ++j) f.var(j).objective = 0.0;
    auto fc = t::run_cbc(cbc, t::write_model(f, dir, "f.mps", true));
    if (fc.status == "infeasible")
      c.status = "infeasible";
    else if (fc.status != "optimal")
      return std::nullopt;
  }
  if (m.sense() == objective_sense::maximize) c.objective = -c.objective;
  return c;
}

void compare(const t::random_model_options& opt, std::uint64_t first_seed, int count,
             const char* what) {
  auto cbc = t::find_program("cbc");
  auto glpsol = t::find_program("glpsol");
  if (!cbc || !glpsol) {
    BOOST_TEST_MESSAGE("cbc or glpsol not installed: skipping the " << what << " oracle test");
    return;
  }
  t::scratch_dir dir;
  tally n;
  for (std::uint64_t seed = first_seed; seed < first_seed + static_cast<std::uint64_t>(count);
       ++seed) {
    model m = t::random_model(seed, opt);
    auto truth = consensus(m, *cbc, *glpsol, dir, seed);
    if (!truth) {
      ++n.skipped;
      continue;
    }
    ++n.compared;
    result r = solve(m);
    BOOST_TEST_CONTEXT(what << " seed " << seed << ": ours " << to_string(r.status) << " "
                            << r.objective << " (" << r.message << "), oracles " << truth->status
                            << " " << truth->objective) {
      BOOST_TEST(std::string(to_string(r.status)) == truth->status);
      if (truth->status == "optimal" && r.status == status::optimal) {
        BOOST_TEST(t::same_objective(r.objective, truth->objective, 1e-6));
        BOOST_TEST_REQUIRE(r.x.size() == static_cast<std::size_t>(m.num_variables()));
        BOOST_TEST(m.check(r.x).max() <= 1e-6);
        BOOST_TEST(t::same_objective(m.objective_value(r.x), r.objective, 1e-9));
      }
    }
  }
  BOOST_TEST_MESSAGE(what << ": " << n.compared << " instances compared, " << n.skipped
                          << " skipped");
  // Nearly every instance must be decided by both oracles, or the test proves little.
  BOOST_TEST(n.compared >= count * 9 / 10);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(oracle)

BOOST_AUTO_TEST_CASE(random_milps_match_cbc_and_glpsol) {
  compare(t::random_model_options{}, 1000, 140, "MILP");
}

BOOST_AUTO_TEST_CASE(random_lps_match_cbc_and_glpsol) {
  t::random_model_options o;
  o.integers = false;
  compare(o, 5000, 60, "LP");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_oracle_test

// The planning half of the Python module: plan, translate, simulate and run_agent, each a call
// of the library's own function with the GIL released (and Ctrl-C cancelling the planner).

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/agent/loop.hpp>
#include <vernacopter/agent/offline_backend.hpp>
#include <vernacopter/agent/prompts.hpp>
#include <vernacopter/agent/record.hpp>
#include <vernacopter/mission/path_analysis.hpp>
#include <vernacopter/mission/task_check.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/plan/result_json.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/text/names.hpp>
#include <vernacopter/translate/translate.hpp>
#ifdef VERNACOPTER_AGENT_HTTP
#include <vernacopter/agent/openai.hpp>
#endif

#include "common.hpp"
#include "prompt_dirs.hpp"  // tools/vernacopter/: where `vernacopter plan` finds its prompts

namespace vernacopter::python {

std::string& share_dir();  // module.cpp: the package's data directory, "" if none

namespace {

/// A plan with what the CLI reports beside it: the task checks and the path in words.
struct plan_object {
  plan::result r;
  formula_object f;
  mission::task_report tasks;
  std::string analysis;
};

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

/// The sample times k*dt of a plan with `n` samples.
py::array_t<double> sample_times(Eigen::Index n, double dt) {
  Eigen::VectorXd t(n);
  for (Eigen::Index k = 0; k < n; ++k) t[k] = static_cast<double>(k) * dt;
  return to_numpy(std::move(t));
}

/// Runs `work` interruptibly; a cancelled solve (Ctrl-C) is KeyboardInterrupt even if the
/// signal arrived while the runner was not polling, and bad options are ValueError.
template <class F>
auto interruptible(F&& work) {
  std::atomic<bool> cancel{false};
  try {
    return run_interruptible(cancel, [&] { return work(&cancel); });
  } catch (const milp::cancelled&) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

plan_object plan_call(const scenario_ptr& sc, const formula_object& f, double time_limit,
                      bool first_plan, std::optional<double> margin, double robustness_weight,
                      bool polish, bool diagnose) {
  plan::options o;
  o.time_limit = time_limit;
  o.first_plan_only = first_plan;
  if (margin) o.margin = *margin;
  o.robustness_weight = robustness_weight;
  o.polish = polish;
  o.diagnose = diagnose;
  if (!(o.time_limit > 0)) throw py::value_error("time_limit must be positive");
  if (!(o.robustness_weight >= 0 && o.robustness_weight <= milp::max_coefficient))
    throw py::value_error("robustness_weight must be between 0 and 1e15");
  return interruptible([&](const std::atomic<bool>* cancel) {
    o.cancel = cancel;
    plan_object out{plan::solve(sc->s, f.f, o), f, {}, {}};
    if (out.r.has_plan()) {
      const mission::path p = out.r.path();
      out.tasks = mission::check_tasks(p, sc->s);
      out.analysis = mission::analyze_path(p, sc->s).text();
    }
    return out;
  });
}

/// The simulation options from the keyword arguments (the CLI's --wind, --gust, --gusts,
/// --noise, --seed, --smoothing, --no-feed-forward).
sim::options sim_options(const std::vector<std::vector<double>>& gusts,
                         const std::optional<std::vector<double>>& wind,
                         const std::optional<std::vector<double>>& random_gusts, double noise,
                         std::uint64_t seed, bool feed_forward, double smoothing) {
  sim::options so;
  for (const auto& g : gusts) {
    if (g.size() != 5)
      throw py::value_error("a gust is (start, duration, vx, vy, vz): 5 numbers, got " +
                            std::to_string(g.size()));
    so.disturb.gusts.push_back({g[0], g[1], {g[2], g[3], g[4]}});
  }
  if (wind) {
    if (wind->size() != 3) throw py::value_error("wind is (vx, vy, vz)");
    so.disturb.wind = {(*wind)[0], (*wind)[1], (*wind)[2]};
  }
  if (random_gusts) {
    if (random_gusts->size() != 2) throw py::value_error("random_gusts is (rate, speed)");
    so.disturb.random_gust_rate = (*random_gusts)[0];
    so.disturb.random_gust_speed = (*random_gusts)[1];
  }
  so.disturb.position_noise = so.disturb.velocity_noise = noise;
  so.disturb.seed = seed;
  so.feed_forward = feed_forward;
  so.smoothing = smoothing;
  return so;
}

template <class Plan>
sim::flight fly(const scenario_ptr& sc, const Plan& p, const stl::formula& spec,
                const sim::options& so) {
  try {
    py::gil_scoped_release release;
    return sim::simulate(sc->s, p, spec, so);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

/// The agent's run with its scenario (to parse the final formula for simulate()).
struct agent_object {
  agent::run_record rec;
  scenario_ptr scenario;
};

/// The prompt directory: `given`, else as `vernacopter plan` finds it, with the package's own
/// tree (share_dir()/prompts) right after VERNACOPTER_PROMPTS_DIR.
std::filesystem::path prompts_for(const std::optional<std::string>& given) {
  if (given) return *given;
  const char* env = std::getenv("VERNACOPTER_PROMPTS_DIR");
  const std::filesystem::path own = std::filesystem::path(share_dir()) / "prompts";
  std::error_code ec;
  if (!(env && *env) && !share_dir().empty() &&
      std::filesystem::is_regular_file(own / agent::prompt_files[0], ec))
    return own;
  return cli::prompt_dir(std::nullopt);
}

agent_object run_agent(const scenario_ptr& sc, const std::string& command,
                       const std::string& backend_name, const std::string& model,
                       const std::optional<std::string>& base_url,
                       const std::optional<std::string>& api_key, double time_limit,
                       bool first_plan, const std::string& checkers,
                       const std::optional<std::string>& times, double temperature,
                       std::optional<long> seed, std::optional<int> max_tokens, double timeout,
                       int retries, const std::optional<std::string>& prompts) {
  agent::run_config cfg;
  const auto named = agent::parse_checkers(checkers);
  if (!named)
    throw py::value_error(text::unknown_name(agent::checkers_names, "checkers", checkers));
  cfg.syntax_checker = agent::asks_syntax(*named);
  cfg.semantic_checker = agent::asks_semantic(*named);
  const std::string unit_name = times.value_or(backend_name == "openai" ? "seconds" : "steps");
  const auto unit = agent::parse_time_unit(unit_name);
  if (!unit) throw py::value_error(text::unknown_name(agent::time_unit_names, "times", unit_name));
  cfg.times = *unit;
  cfg.chat.model = model;
  cfg.chat.temperature = temperature;
  if (!(temperature >= 0 && temperature <= 2))
    throw py::value_error("temperature must be between 0 and 2");
  cfg.chat.seed = seed;
  if (max_tokens && *max_tokens < 1) throw py::value_error("max_tokens must be at least 1");
  cfg.chat.max_tokens = max_tokens;
  if (!(timeout > 0)) throw py::value_error("timeout must be positive (1e9 or inf: no limit)");
  cfg.chat.timeout = timeout;
  if (!(time_limit > 0)) throw py::value_error("time_limit must be positive");
  cfg.planner.time_limit = time_limit;
  cfg.planner.first_plan_only = first_plan;
  if (retries < 1 || retries > 100) throw py::value_error("retries must be from 1 to 100");
  std::unique_ptr<agent::backend> b;
  try {
    cfg.prompts = agent::load_prompts(prompts_for(prompts));
    if (backend_name == "offline") {
      b = std::make_unique<agent::offline_backend>(sc->s);
    } else if (backend_name == "openai") {
#ifdef VERNACOPTER_AGENT_HTTP
      agent::openai_config oc = agent::openai_config::from_environment();
      if (base_url) oc.base_url = *base_url;
      if (api_key) oc.api_key = *api_key;
      oc.max_tries = retries;
      b = std::make_unique<agent::openai_backend>(oc);
#else
      (void)base_url;
      (void)api_key;
      throw agent::backend_error(
          "this build has no HTTP backend (configure with -DVERNACOPTER_WITH_HTTP=ON)");
#endif
    } else {
      throw py::value_error("backend must be 'offline' or 'openai', not '" + backend_name + "'");
    }
  } catch (const agent::prompt_error& e) {
    PyErr_SetString(errors().backend_error.ptr(), e.what());
    throw py::error_already_set();
  } catch (const agent::backend_error& e) {
    PyErr_SetString(errors().backend_error.ptr(), e.what());
    throw py::error_already_set();
  }
  agent_object out{interruptible([&](const std::atomic<bool>* cancel) {
                     cfg.planner.cancel = cancel;
                     return agent::run(cfg, *b, sc->s, command);
                   }),
                   sc};
  if (out.rec.backend_failed) {
    PyErr_SetString(errors().backend_error.ptr(), out.rec.reason.c_str());
    throw py::error_already_set();
  }
  return out;
}

/// simulate(scenario, result, gusts=..., ...) for one kind of result; `flyer` flies it.
template <class Result, class F>
void def_simulate(py::module_& m, const char* doc, F flyer) {
  m.def(
      "simulate",
      [flyer](const scenario_ptr& sc, const Result& r,
              const std::vector<std::vector<double>>& gusts,
              const std::optional<std::vector<double>>& wind,
              const std::optional<std::vector<double>>& random_gusts, double noise,
              std::uint64_t seed, bool feed_forward, double smoothing) {
        return flyer(sc, r,
                     sim_options(gusts, wind, random_gusts, noise, seed, feed_forward, smoothing));
      },
      py::arg("scenario"), py::arg("result"), py::kw_only(),
      py::arg("gusts") = std::vector<std::vector<double>>{}, py::arg("wind") = py::none(),
      py::arg("random_gusts") = py::none(), py::arg("noise") = 0.0, py::arg("seed") = 1,
      py::arg("feed_forward") = true, py::arg("smoothing") = 0.25, doc);
}

/// The flown positions (or, with `reference`, the plan's) at every physics step, 3 × M.
py::array_t<double> track(const sim::flight& f, bool reference) {
  Eigen::MatrixXd p(3, static_cast<Eigen::Index>(f.samples.size()));
  for (std::size_t i = 0; i < f.samples.size(); ++i)
    p.col(static_cast<Eigen::Index>(i)) = reference ? f.samples[i].ref : f.samples[i].p;
  return to_numpy(std::move(p));
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<plan_object>(m, "PlanResult", R"(What plan() returns: the status, the verified plan
and the checks, as `vernacopter solve --json` reports them.)")
      .def_property_readonly(
          "status", [](const plan_object& p) { return std::string(plan::to_string(p.r.status)); },
          "satisfied, infeasible, limit, invalid_spec, unverified or error.")
      .def_property_readonly(
          "message", [](const plan_object& p) { return p.r.message; },
          "What went wrong, for every status but satisfied.")
      .def_property_readonly(
          "robustness", [](const plan_object& p) { return p.r.robustness; },
          "rho(formula, 0) of the plan by the independent evaluator (NaN "
          "without a plan).")
      .def_property_readonly(
          "segment_robustness", [](const plan_object& p) { return p.r.segment_robustness; },
          "The same on the segments between samples (segment safety; +inf without it).")
      .def_property_readonly(
          "states", [](const plan_object& p) { return to_numpy(p.r.states); },
          "numpy (6, N+1): x, y, z, vx, vy, vz per sample (empty without a plan); a fresh array "
          "on each access.")
      .def_property_readonly(
          "accelerations", [](const plan_object& p) { return to_numpy(p.r.accelerations); },
          "numpy (3, N): the acceleration held over each step.")
      .def_property_readonly(
          "times", [](const plan_object& p) { return sample_times(p.r.states.cols(), p.r.dt); },
          "numpy (N+1,): the sample times k*dt, s.")
      .def_property_readonly(
          "dt", [](const plan_object& p) { return p.r.dt; }, "Seconds per step.")
      .def_property_readonly(
          "has_plan", [](const plan_object& p) { return p.r.has_plan(); },
          "Whether there is a path (satisfied or unverified).")
      .def_property_readonly(
          "goal_reaching", [](const plan_object& p) { return p.tasks.goal_reaching; },
          "The task check: every goal reached (keys first, as the scene asks).")
      .def_property_readonly(
          "collision_free", [](const plan_object& p) { return p.tasks.collision_free; },
          "The task check: no obstacle entered, on the segments too.")
      .def_property_readonly(
          "task_problems", [](const plan_object& p) { return p.tasks.problems; },
          "One sentence per failed task condition.")
      .def_property_readonly(
          "path_analysis", [](const plan_object& p) { return p.analysis; },
          "The path in words: which objects it is inside, and when.")
      .def_property_readonly(
          "diagnosis",
          [](const plan_object& p) -> py::object {
            return p.r.diagnosis ? json_to_python(plan::to_json(*p.r.diagnosis)) : py::none();
          },
          "For infeasible: a dict of conjuncts, conflict, culprits, window_fixes, complete and "
          "text (which conjuncts cannot hold together); None otherwise.")
      .def_property_readonly(
          "effort", [](const plan_object& p) { return p.r.effort; }, "sum |a| of the plan.")
      .def_property_readonly(
          "quadratic_cost", [](const plan_object& p) { return p.r.quadratic_cost; },
          "sum |a|^2 of the plan.")
      .def_property_readonly(
          "stats",
          [](const plan_object& p) {
            const auto& s = p.r.stats;
            py::dict d;
            d["rows"] = s.rows;
            d["columns"] = s.columns;
            d["binaries"] = s.binaries;
            d["nodes"] = s.nodes;
            d["gap"] = s.gap;
            d["first_plan_seconds"] = s.first_plan_seconds;
            d["solve_seconds"] = s.seconds;
            d["polished"] = s.polished;
            d["stopped_stale"] = s.stopped_stale;
            d["lazy_rounds"] = s.lazy_rounds;
            return d;
          },
          "The solver's figures (rows, columns, binaries, nodes, gap, first_plan_seconds, "
          "solve_seconds, polished, stopped_stale, lazy_rounds).")
      .def_property_readonly(
          "formula", [](const plan_object& p) { return p.f; }, "The Formula that was planned.")
      .def("__repr__", [](const plan_object& p) {
        return "PlanResult(status='" + std::string(plan::to_string(p.r.status)) +
               "', robustness=" + py::repr(py::float_(p.r.robustness)).cast<std::string>() + ")";
      });

  m.def("plan", &plan_call, py::arg("scenario"), py::arg("formula"), py::kw_only(),
        py::arg("time_limit") = 10.0, py::arg("first_plan") = false, py::arg("margin") = py::none(),
        py::arg("robustness_weight") = 0.0, py::arg("polish") = true, py::arg("diagnose") = true,
        R"(Plans a trajectory that satisfies `formula` in `scenario` (as `vernacopter solve` does):
the big-M MILP over the double integrator, the bundled solver, the QP polish and the independent
robustness check.

time_limit: seconds for the MILP search (1e9 or more: none). first_plan: stop at the first plan.
margin: the robustness in metres every predicate keeps (default 0, as plan::options; the CLI's
  plan and simulate default to the margin the flight needs). robustness_weight: also maximise robustness with this weight (0 to 1e15).
polish: smooth the plan (min sum |a|^2). diagnose: on infeasibility, say which conjuncts conflict.
Returns a PlanResult. The GIL is released while it plans; Ctrl-C (KeyboardInterrupt) stops the
solver within one branch-and-bound node and raises KeyboardInterrupt here. Raises ValueError for
bad options.)");

  struct translation_object {
    translate::translation t;
    std::optional<formula_object> f;
  };
  using tr = translation_object;
  py::class_<tr>(m, "Translation", R"(What translate() returns: the formula or a refusal, with how
the command was read.)")
      .def_property_readonly(
          "refused", [](const tr& x) { return x.t.refused; }, "The command was not translated.")
      .def_property_readonly(
          "formula", [](const tr& x) { return x.f; },
          "The Formula (in steps), or None when refused.")
      .def_property_readonly(
          "spec_text", [](const tr& x) { return x.t.spec_text; },
          "The formula in the mathematical syntax, times in seconds ('' if refused).")
      .def_property_readonly(
          "text", [](const tr& x) { return x.t.text; },
          "The reply a language model would give (the explanation, then <spec>).")
      .def_property_readonly(
          "explanation", [](const tr& x) { return x.t.explanation; },
          "How it was read, one sentence per goal, order, restriction and limit.")
      .def_property_readonly(
          "reason", [](const tr& x) { return x.t.reason; }, "When refused: why.")
      .def_property_readonly(
          "question", [](const tr& x) { return x.t.question; },
          "When refused: whether a person could settle it by answering a question.")
      .def_property_readonly(
          "unread",
          [](const tr& x) {
            py::list out;
            for (const auto& w : x.t.unread) out.append(py::make_tuple(w.begin, w.end));
            return out;
          },
          "When refused: the (begin, end) word spans it could not place.")
      .def("__repr__", [](const tr& x) {
        return x.t.refused
                   ? "Translation(refused: " + x.t.reason.substr(0, x.t.reason.find('\n')) + ")"
                   : "Translation('" + x.t.spec_text + "')";
      });

  m.def(
      "translate",
      [](const std::string& command, const scenario_ptr& sc) {
        tr out;
        {
          py::gil_scoped_release release;
          out.t = translate::translate(command, sc->s);
        }
        if (out.t.spec) out.f = formula_object{*out.t.spec, sc};
        return out;
      },
      py::arg("command"), py::arg("scenario"),
      R"(Translates a command in plain English into STL with the offline translator (as
`vernacopter translate` does; no model, no network). Returns a Translation: .formula (a Formula,
or None when refused), .spec_text, .explanation, or .refused with .reason and .unread.)");

  py::class_<sim::flight>(m, "Flight", R"(What simulate() returns: a Crazyflie 2.x flown by the
cascaded PID along the plan, judged like the plan.)")
      .def_property_readonly(
          "times",
          [](const sim::flight& f) {
            std::vector<double> t;
            t.reserve(f.samples.size());
            for (const auto& s : f.samples) t.push_back(s.t);
            return to_numpy(t);
          },
          "numpy (M,): the time of every physics step, s.")
      .def_property_readonly(
          "positions", [](const sim::flight& f) { return track(f, false); },
          "numpy (3, M): the flown position at every physics step.")
      .def_property_readonly(
          "references", [](const sim::flight& f) { return track(f, true); },
          "numpy (3, M): the plan's position at every physics step.")
      .def_property_readonly(
          "flown_states", [](const sim::flight& f) { return to_numpy(f.flown_states); },
          "numpy (6, N+1): the flown state at the plan's sample times.")
      .def_property_readonly(
          "plan_times", [](const sim::flight& f) { return to_numpy(f.plan_times); },
          "numpy (N+1,): the flight times of the plan's samples.")
      .def_readonly("planned_robustness", &sim::flight::planned_robustness,
                    "rho of the plan's samples.")
      .def_readonly("flown_robustness", &sim::flight::flown_robustness,
                    "rho of the flown states at the plan's sample times.")
      .def_property_readonly(
          "max_tracking_error", [](const sim::flight& f) { return f.error.max; },
          "m, the largest distance from the plan.")
      .def_property_readonly(
          "rms_tracking_error", [](const sim::flight& f) { return f.error.rms; },
          "m, the RMS distance from the plan.")
      .def_property_readonly(
          "flown_goal_reaching", [](const sim::flight& f) { return f.flown_tasks.goal_reaching; },
          "The task check on the flown path (every physics step).")
      .def_property_readonly(
          "flown_collision_free", [](const sim::flight& f) { return f.flown_tasks.collision_free; },
          "The task check on the flown path (every physics step).")
      .def_property_readonly("kept_promises", &sim::flight::kept_promises,
                             "The flight did everything the plan promised.")
      .def_property_readonly(
          "broken",
          [](const sim::flight& f) {
            py::list out;
            for (const auto& b : f.broken) {
              py::dict d;
              d["what"] = b.what;
              d["t"] = b.t;
              d["where"] = b.where;
              out.append(d);
            }
            return out;
          },
          "The plan's promises the flight broke: dicts of what, t (s), where (x, y, z).")
      .def_property_readonly(
          "gusts",
          [](const sim::flight& f) {
            py::list out;
            for (const auto& g : f.gusts)
              out.append(py::make_tuple(g.start, g.duration, g.velocity.x(), g.velocity.y(),
                                        g.velocity.z()));
            return out;
          },
          "Every gust that blew (given and random): (start, duration, vx, vy, vz).")
      .def_readonly("diverged_at", &sim::flight::diverged_at,
                    "When the flight diverged and stopped (NaN if it did not).")
      .def_readonly("sim_seconds", &sim::flight::sim_seconds, "Simulated time, s.")
      .def("text", &sim::flight::text, "A few lines, as `vernacopter simulate` prints them.");

  const char* simulate_doc =
      R"(Flies a plan (as `vernacopter simulate` does): a Crazyflie 2.x rigid body under a cascaded
PID at the plan's own timing, judged like the plan (tracking error, robustness of the flown
states, task checks, broken promises).

result: a PlanResult with a plan, or an AgentRun. gusts: (start, duration, vx, vy, vz) tuples,
"1 - cosine" gusts (s, s, m/s). wind: constant (vx, vy, vz). random_gusts: (rate per s, peak
speed m/s). noise: sensor noise, m and m/s. seed: of the random gusts and the noise.
Returns a Flight. The GIL is released while it flies. Raises ValueError for a result without a
plan or bad disturbances.)";
  def_simulate<plan_object>(
      m, simulate_doc, [](const scenario_ptr& sc, const plan_object& p, const sim::options& so) {
        if (!p.r.has_plan())
          throw py::value_error("simulate: the result has no plan (status " +
                                std::string(plan::to_string(p.r.status)) + ")");
        return fly(sc, p.r, p.f.f, so);
      });

  py::class_<agent_object>(m, "AgentRun", R"(What run_agent() returns: the VernaCopter loops'
record, as `vernacopter plan --json` reports it.)")
      .def_property_readonly(
          "status",
          [](const agent_object& a) { return std::string(agent::to_string(a.rec.status)); },
          "satisfied, infeasible, invalid_spec, limit, rejected, no_spec, transcript_exhausted or "
          "error.")
      .def_property_readonly(
          "success", [](const agent_object& a) { return a.rec.success(); },
          "satisfied, goal-reaching and collision-free.")
      .def_property_readonly(
          "reason", [](const agent_object& a) { return a.rec.reason; },
          "Why it ended so, for every status but satisfied.")
      .def_property_readonly(
          "spec", [](const agent_object& a) { return a.rec.spec; },
          "The spec as the model (or the translator) wrote it.")
      .def_property_readonly(
          "formula", [](const agent_object& a) { return a.rec.formula; },
          "The planned formula, printed ('' if none).")
      .def_property_readonly(
          "robustness", [](const agent_object& a) { return a.rec.robustness; },
          "rho of the final plan (NaN without one).")
      .def_property_readonly(
          "states", [](const agent_object& a) { return to_numpy(a.rec.states); },
          "numpy (6, samples): the planner's states.")
      .def_property_readonly(
          "times",
          [](const agent_object& a) { return sample_times(a.rec.states.cols(), a.rec.dt); },
          "numpy (samples,): the sample times, s.")
      .def_property_readonly(
          "goal_reaching", [](const agent_object& a) { return a.rec.goal_reaching; },
          "The task check on the final path.")
      .def_property_readonly(
          "collision_free", [](const agent_object& a) { return a.rec.collision_free; },
          "The task check on the final path.")
      .def_property_readonly(
          "llm_calls", [](const agent_object& a) { return a.rec.llm_calls; }, "Backend calls made.")
      .def_property_readonly(
          "record", [](const agent_object& a) { return json_to_python(agent::to_json(a.rec)); },
          "The whole record as a dict (the JSON `vernacopter plan --json` prints: calls, attempts, "
          "segments, timings).");

  def_simulate<agent_object>(
      m, simulate_doc, [](const scenario_ptr& sc, const agent_object& a, const sim::options& so) {
        if (a.rec.states.cols() == 0 || a.rec.formula.empty())
          throw py::value_error("simulate: the run has no plan (status " +
                                std::string(agent::to_string(a.rec.status)) + ")");
        return fly(sc, a.rec, stl::parse(a.rec.formula, sc->s.scene(), sc->s.parse_options()), so);
      });

  m.def("run_agent", &run_agent, py::arg("scenario"), py::arg("command"),
        py::arg("backend") = "offline", py::kw_only(), py::arg("model") = "gpt-4o",
        py::arg("base_url") = py::none(), py::arg("api_key") = py::none(),
        py::arg("time_limit") = 10.0, py::arg("first_plan") = false, py::arg("checkers") = "both",
        py::arg("times") = py::none(), py::arg("temperature") = 0.3, py::arg("seed") = py::none(),
        py::arg("max_tokens") = py::none(), py::arg("timeout") = 120.0, py::arg("retries") = 5,
        py::arg("prompts") = py::none(),
        R"(Runs the VernaCopter loops one-shot on `command` (as `vernacopter plan --one-shot` does):
the planning assistant writes STL, the syntax checker repairs it, the planner plans it, the
semantic checker judges the path.

backend: 'offline' (the offline translator, no model; the semantic checker is skipped) or
  'openai' (any OpenAI-compatible chat server over HTTP; base_url and api_key default to
  OPENAI_BASE_URL and OPENAI_API_KEY; needs a build with libcurl).
checkers: none, syntax, semantic or both. times: 'seconds' or 'steps' (default: seconds for
  openai, steps for offline). prompts: a directory of prompt files (default: the installed ones).
Returns an AgentRun. The GIL is released while it runs; Ctrl-C stops the planner (an HTTP
request in flight ends at its timeout first). Raises BackendError when the backend cannot be
used (no HTTP in this build, prompts missing, a refused key, a server that stays down).)");
}

}  // namespace vernacopter::python

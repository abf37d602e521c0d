// The C++ side of benchmarks/python/robustness.py: stl::robustness_signal of a parsed spec on
// the states that the script wrote (float64, rows × cols in C order), each call's CPU time on
// this thread, REPS times, on the same memory as numpy's C-order array (a row-major
// Eigen::Map, what the module reads) and on a column-major Eigen::MatrixXd copy (C++'s own
// layout). Prints one JSON object of the seconds.
//   bench_python_robustness SCENARIO.json SPEC STATES.bin ROWS COLS REPS
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>

namespace stl = vernacopter::stl;

/// This thread's CPU time, s (what Python's time.thread_time() reads).
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// CPU seconds of each of `reps` calls.
template <class M>
std::vector<double> time_signal(const stl::formula& f, const M& m, int reps, double& check) {
  std::vector<double> out;
  for (int r = 0; r < reps; ++r) {
    const double t0 = thread_seconds();
    const Eigen::VectorXd s = stl::robustness_signal(f, m);
    out.push_back(thread_seconds() - t0);
    check = s[0] + s[s.size() - 1];
  }
  return out;
}

void print(const char* name, const std::vector<double>& v, bool last) {
  std::cout << '"' << name << "\": [";
  for (std::size_t i = 0; i < v.size(); ++i) std::cout << (i ? ", " : "") << v[i];
  std::cout << ']' << (last ? "" : ", ");
}

int main(int argc, char** argv) {
  if (argc != 7) {
    std::cerr << "usage: bench_python_robustness SCENARIO.json SPEC STATES.bin ROWS COLS REPS\n";
    return 2;
  }
  const auto sc = vernacopter::mission::load_scenario(argv[1]);
  const stl::formula f = stl::parse(argv[2], sc.scene(), sc.parse_options());
  const Eigen::Index rows = std::stol(argv[4]), cols = std::stol(argv[5]);
  const int reps = std::stoi(argv[6]);
  std::vector<double> data(static_cast<std::size_t>(rows * cols));
  std::ifstream in(argv[3], std::ios::binary);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * 8));
  if (!in) {
    std::cerr << "cannot read " << argv[3] << '\n';
    return 2;
  }
  using row_major = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const row_major, 0, Eigen::OuterStride<>> c_order(data.data(), rows, cols,
                                                                     Eigen::OuterStride<>(cols));
  const Eigen::MatrixXd column_major = c_order;
  double a = 0, b = 0;
  std::cout.precision(17);
  std::cout << '{';
  print("c_order", time_signal(f, c_order, reps, a), false);
  print("column_major", time_signal(f, column_major, reps, b), false);
  std::cout << "\"check\": [" << a << ", " << b << "]}\n";
}

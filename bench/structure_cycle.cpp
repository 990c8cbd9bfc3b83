#include "bench/structure_cycle.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "bench/support.hpp"

namespace plunge::bench {

namespace {

void append(std::vector<double>& out, const double* p, std::size_t n) {
  out.insert(out.end(), p, p + n);
}

void capture(const CycleSubject& s, const Structure& st, std::vector<double>& out) {
  const NodeData& nd = st.nodes;
  for (const Vec3Array* a : {&nd.x, &nd.v, &nd.a, &nd.f, &nd.w, &nd.alpha, &nd.moment})
    append(out, a->data(), static_cast<std::size_t>(a->size()));
  for (const auto& set : st.sets)
    s.capture_set(*set, out);
}

}  // namespace

void parse_cycle_options(int argc, char** argv, const std::string& usage, int* size,
                         std::size_t axes, CycleRuns& runs) {
  auto fail = [&](const std::string& error) {
    fmt::print(stderr, "{}\nusage: {}\n", error, usage);
    std::exit(2);
  };
  auto positive = [&](const std::string& text) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v <= 0 || v > 100000)
      fail(fmt::format("not a positive count: {}", text));
    return static_cast<int>(v);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) fail(fmt::format("{} needs a value", a));
      return argv[++i];
    };
    if (a == "--size") {
      for (std::size_t k = 0; k < axes; ++k)
        size[k] = positive(next());
    } else if (a == "--steps") {
      runs.steps = positive(next());
    } else if (a == "--warmup") {
      runs.warmup = positive(next());
    } else if (a == "--repeat") {
      runs.repeat = positive(next());
    } else if (a == "--threads") {
      runs.threads.clear();
      const std::string list = next();
      for (std::size_t p = 0; p <= list.size();) {
        const std::size_t q = std::min(list.find(',', p), list.size());
        runs.threads.push_back(positive(list.substr(p, q - p)));
        p = q + 1;
      }
    } else if (a == "--help" || a == "-h") {
      fail("grind time of the Lagrangian cycle");
    } else {
      fail(fmt::format("unknown option {}", a));
    }
  }
}

void Phases::keep_best(const Phases& p) {
  if (p.step < step) share = p.share;
  step = std::min(step, p.step);
  stable = std::min(stable, p.stable);
  predict = std::min(predict, p.predict);
  forces = std::min(forces, p.forces);
  correct = std::min(correct, p.correct);
  kernel = std::min(kernel, p.kernel);
}

RunResult run_cycle(const CycleSubject& s, const CycleRuns& o, int threads) {
  omp_set_num_threads(threads);
  RunResult r;
  Structure st = s.make_structure();
  // Initial forces and accelerations (dt = 0), as Cycle::prepare.
  st.compute_forces(0.0, 0.0);
  st.correct(0.0, 0.0);
  const double dt_scale = 0.9;  // TimeControl's default
  double t = 0.0, dt = 0.0;
  auto step = [&](Phases* p) {
    Clock::time_point t0 = Clock::now();
    dt = dt_scale * st.stable_step(dt).dt;
    if (p) p->stable += seconds_since(t0);
    t0 = Clock::now();
    st.predict(t, dt);
    if (p) p->predict += seconds_since(t0);
    t0 = Clock::now();
    st.compute_forces(t + dt, dt);
    if (p) p->forces += seconds_since(t0);
    t0 = Clock::now();
    st.correct(t + dt, dt);
    if (p) p->correct += seconds_since(t0);
    t += dt;
  };
  for (int k = 0; k < o.warmup; ++k)
    step(nullptr);

  const long long alloc0 = allocations();
  const double cpu0 = process_cpu_seconds();
  const Clock::time_point start = Clock::now();
  for (int k = 0; k < o.steps; ++k)
    step(&r.time);
  r.time.step = seconds_since(start);
  r.time.share = (process_cpu_seconds() - cpu0) / (threads * r.time.step);
  r.allocations = allocations() - alloc0;

  ElementSet& b = *st.sets.front();
  Index plastic = 0;
  for (Index e = 0; e < b.size(); ++e) {
    const double eps = s.plastic_strain(b, e);
    plastic += eps > 0.0 ? 1 : 0;
    r.max_plastic_strain = std::max(r.max_plastic_strain, eps);
  }
  r.plastic_fraction = static_cast<double>(plastic) / static_cast<double>(b.size());
  r.dt = dt;
  r.end_time = t;
  capture(s, st, r.state);

  // The element kernel alone, on the final positions and velocities (each call applies the
  // same strain increment again, so the plastic return keeps running).
  const long long alloc1 = allocations();
  const Clock::time_point k0 = Clock::now();
  for (int k = 0; k < o.steps; ++k) {
    const SetStepReport rep = b.internal_forces(st.nodes, dt);
    if (rep.failed >= 0) {
      fmt::print(stderr, "degenerate element in the kernel loop (element {})\n", rep.failed);
      std::exit(1);
    }
  }
  r.time.kernel = seconds_since(k0);
  r.allocations += allocations() - alloc1;
  capture(s, st, r.state);
  return r;
}

int report_cycle(const CycleSubject& s, const CycleRuns& o) {
  fmt::print("{}\n", s.title);
  fmt::print("build: {}, {} compiled; omp_get_num_procs() = {}\n", isa(),
#ifdef NDEBUG
             "optimised (NDEBUG)",
#else
             "assertions on",
#endif
             omp_get_num_procs());
  fmt::print(
      "warm-up {} steps, timed {} steps, best of {} repetitions (thread counts "
      "interleaved)\n\n",
      o.warmup, o.steps, o.repeat);

  std::vector<Phases> best(o.threads.size());
  for (Phases& p : best)
    p.step = p.stable = p.predict = p.forces = p.correct = p.kernel =
        std::numeric_limits<double>::infinity();
  SameState same;
  long long allocations = 0;
  RunResult last;
  const double per = 1e9 / (static_cast<double>(s.elements) * o.steps);
  for (int rep = 0; rep < o.repeat; ++rep) {
    for (std::size_t ti = 0; ti < o.threads.size(); ++ti) {
      RunResult r = run_cycle(s, o, o.threads[ti]);
      best[ti].keep_best(r.time);
      allocations += r.allocations;
      fmt::print(
          "  repetition {} threads {}: step {:7.1f} kernel {:7.1f} ns/element-cycle, CPU "
          "share {:3.0f} %, load average {}\n",
          rep, o.threads[ti], r.time.step * per, r.time.kernel * per, 100.0 * r.time.share,
          load_average());
      same.check(r.state);
      last = std::move(r);
    }
  }

  fmt::print(
      "\nsimulated {:.3e} s in {} steps (dt {:.3e} s); plastic elements {:.1f} %, max "
      "plastic strain {:.4f}\n\n",
      last.end_time, o.warmup + o.steps, last.dt, 100.0 * last.plastic_fraction,
      last.max_plastic_strain);
  fmt::print("grind time, ns per element-cycle (best of {}):\n", o.repeat);
  fmt::print("{:>7} | {:>8} | {:>8} | {:>11} | {:>8} | {:>14} | {:>8} | {:>8} | {:>9}\n", "threads",
             "step", "kernel", "stable_step", "predict", "compute_forces", "correct", "speed-up",
             "CPU share");
  fmt::print("{:-<7}-+-{:-<8}-+-{:-<8}-+-{:-<11}-+-{:-<8}-+-{:-<14}-+-{:-<8}-+-{:-<8}-+-{:-<9}\n",
             "", "", "", "", "", "", "", "", "");
  for (std::size_t ti = 0; ti < o.threads.size(); ++ti) {
    const Phases& p = best[ti];
    fmt::print(
        "{:>7} | {:>8.1f} | {:>8.1f} | {:>11.1f} | {:>8.1f} | {:>14.1f} | {:>8.1f} | "
        "{:>7.2f}x | {:>7.0f} %\n",
        o.threads[ti], p.step * per, p.kernel * per, p.stable * per, p.predict * per,
        p.forces * per, p.correct * per, best.front().step / p.step, 100.0 * p.share);
  }
  fmt::print(
      "(step = stable_step + predict + compute_forces + correct; compute_forces = kernel "
      "+ nodal gather; kernel = {} alone; CPU share = process CPU time / "
      "(threads x wall time) of the best step loop, below ~95 % when other work shared the "
      "cores)\n\n",
      s.kernel_name);

  bool ok = true;
  const bool yielded = last.plastic_fraction > 0.5;
  fmt::print("{}: {:.1f} % of the elements yielded within the run\n", yielded ? "PASS" : "FAIL",
             100.0 * last.plastic_fraction);
  ok = ok && yielded;
  fmt::print(
      "{}: final state bitwise identical for threads {} over {} repetitions (hash "
      "{:016x}, {} values)\n",
      same.identical() ? "PASS" : "FAIL", fmt::join(o.threads, ", "), o.repeat, same.hash(),
      same.size());
  ok = ok && same.identical();
  fmt::print("{}: {} heap allocations in the timed step and kernel loops\n",
             allocations == 0 ? "PASS" : "FAIL", allocations);
  ok = ok && allocations == 0;

  const auto one = std::find(o.threads.begin(), o.threads.end(), 1);
  if (one != o.threads.end()) {
    const double g = best[static_cast<std::size_t>(one - o.threads.begin())].step * per;
    fmt::print(
        "\nVERDICT: {} - one core {:.1f} ns/element-cycle against the target of at most "
        "{:.0f} ({})\n",
        g <= s.target_ns ? "MEETS the target" : "MISSES the target", g, s.target_ns, s.target_note);
  }
  return ok ? 0 : 1;
}

}  // namespace plunge::bench

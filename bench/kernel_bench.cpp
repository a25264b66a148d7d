// Google Benchmark of the hertz/sjkr contact kernel: ns per neighbor pair for
// touching pairs (the full kernel) and for non-touching pairs (the cutoff test
// the pair loop makes before any square root).
#include "contact_hertz_sjkr.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

using namespace granlube::contact;

namespace {

struct Pair {
  double xi[3], xj[3], ri, rj, meff;
  double vr[3], wi[3], wj[3];
  double history[3];
};

std::vector<Pair> make_pairs(size_t n, bool in_contact)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pair> pairs(n);
  for (auto &p : pairs) {
    p.ri = 0.5;
    p.rj = (u(rng) > 0.0) ? 0.05 : 0.5;
    double d[3] = {u(rng), u(rng), u(rng)};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + 1e-12;
    const double r = (p.ri + p.rj) * (in_contact ? 0.995 : 1.05);
    for (int k = 0; k < 3; ++k) {
      p.xi[k] = 0.0;
      p.xj[k] = r * d[k] / len;
      p.vr[k] = 0.1 * u(rng);
      p.wi[k] = u(rng);
      p.wj[k] = u(rng);
      p.history[k] = 1e-5 * u(rng);
    }
    p.meff = (p.rj < 0.1) ? 4e-4 : 0.5;
  }
  return pairs;
}

void run(benchmark::State &state, bool in_contact, double cohesion)
{
  auto pairs = make_pairs(4096, in_contact);
  const PairConstants c = make_pair_constants(7.1e6, 9.13e6, 0.3, 0.1, cohesion);
  ContactOutput out{};
  double sink = 0.0;
  for (auto _ : state) {
    for (auto &p : pairs) {
      double rsq;
      if (!touching(p.xi, p.xj, p.ri, p.rj, rsq)) continue;
      ContactInput in;
      for (int k = 0; k < 3; ++k) {
        in.dx[k] = p.xi[k] - p.xj[k];
        in.vr[k] = p.vr[k];
        in.wi[k] = p.wi[k];
        in.wj[k] = p.wj[k];
      }
      in.rsq = rsq;
      in.ri = p.ri;
      in.rj = p.rj;
      in.meff = p.meff;
      hertz_sjkr_contact(c, in, p.history, 1e-5, true, false, true, out);
      sink += out.f[0];
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * (int64_t) pairs.size());
}

void Touching(benchmark::State &state) { run(state, true, 8e4); }
void TouchingNoCohesion(benchmark::State &state) { run(state, true, 0.0); }
void NotTouching(benchmark::State &state) { run(state, false, 8e4); }

}    // namespace

BENCHMARK(Touching);
BENCHMARK(TouchingNoCohesion);
BENCHMARK(NotTouching);
BENCHMARK_MAIN();

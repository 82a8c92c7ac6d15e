#include "studies/Experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "engine/Telemetry.hpp"

namespace slungsim {

std::vector<std::string> Experiment::sweptKeys() const {
  std::vector<std::string> keys;
  for (const SweptKey& k : grid) keys.push_back(k.key);
  for (const auto& group : zip) {
    for (const SweptKey& k : group) keys.push_back(k.key);
  }
  for (const RandomKey& k : random) keys.push_back(k.key);
  return keys;
}

std::string stableHash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  // FNV-1a alone changes few output bits for a change near the end (ids of neighbouring runs
  // would look alike); MurmurHash3's finaliser spreads them.
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  char out[17];
  std::snprintf(out, sizeof(out), "%016llx", static_cast<unsigned long long>(h));
  return out;
}

namespace {

/// Draws in [0, 1) from the top 53 bits: the same numbers on every platform, which the
/// standard distributions do not promise.
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::string draw(const RandomKey& r, std::mt19937_64& rng) {
  constexpr double kTwoPi = 6.283185307179586476925;
  switch (r.kind) {
    case RandomKey::Kind::Uniform:
      return formatNumber(r.a + (r.b - r.a) * unit(rng));
    case RandomKey::Kind::LogUniform:
      return formatNumber(std::exp(std::log(r.a) + (std::log(r.b) - std::log(r.a)) * unit(rng)));
    case RandomKey::Kind::Normal: {
      const double u1 = unit(rng), u2 = unit(rng);  // Box-Muller
      return formatNumber(r.a + r.b * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2));
    }
    case RandomKey::Kind::Choice: {
      const auto n = r.choices.size();
      return r.choices[std::min(n - 1, static_cast<std::size_t>(unit(rng) * n))];
    }
  }
  return {};
}

/// Every combination of the given dimensions (first slowest); each dimension is a list of
/// assignments sets.
using Assignment = std::vector<std::pair<std::string, std::string>>;
std::vector<Assignment> cartesian(const std::vector<std::vector<Assignment>>& dims) {
  std::vector<Assignment> out{{}};
  for (const auto& dim : dims) {
    std::vector<Assignment> next;
    next.reserve(out.size() * dim.size());
    for (const Assignment& prefix : out) {
      for (const Assignment& choice : dim) {
        Assignment a = prefix;
        a.insert(a.end(), choice.begin(), choice.end());
        next.push_back(std::move(a));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

std::vector<SweepRun> expandRuns(const Experiment& e) {
  std::vector<std::vector<Assignment>> dims;
  for (const SweptKey& k : e.grid) {
    std::vector<Assignment> dim;
    for (const std::string& v : k.values) dim.push_back({{k.key, v}});
    dims.push_back(std::move(dim));
  }
  for (const auto& group : e.zip) {
    std::vector<Assignment> dim(group.front().values.size());
    for (const SweptKey& k : group) {
      for (std::size_t i = 0; i < k.values.size(); ++i) dim[i].push_back({k.key, k.values[i]});
    }
    dims.push_back(std::move(dim));
  }
  if (e.random_count > 0) {
    std::mt19937_64 rng(e.random_seed);
    std::vector<Assignment> draws(static_cast<std::size_t>(e.random_count));
    for (Assignment& a : draws) {
      for (const RandomKey& r : e.random) a.push_back({r.key, draw(r, rng)});
    }
    dims.push_back(std::move(draws));
  }
  const std::vector<Assignment> points = cartesian(dims);
  std::vector<SweepRun> runs;
  const std::size_t replicates = std::max<std::size_t>(1, e.seeds.size());
  runs.reserve(points.size() * replicates);
  for (const Assignment& point : points) {
    for (std::size_t s = 0; s < replicates; ++s) {
      SweepRun run;
      run.index = runs.size();
      run.values = point;
      run.overrides = e.fixed_set;
      for (const auto& [key, value] : point) run.overrides.push_back(key + "=" + value);
      if (!e.seeds.empty()) {
        run.has_seed = true;
        run.seed = e.seeds[s];
        run.overrides.push_back("seed=" + std::to_string(run.seed));
      }
      std::string identity = e.base;
      for (const std::string& o : run.overrides) identity += "\n" + o;
      run.id = stableHash(identity);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::string experimentHash(const Experiment& e, const std::vector<SweepRun>& runs) {
  std::string all = e.base + (e.keep_telemetry ? "\ntelemetry" : "\nsummary");
  for (const SweepRun& r : runs) all += "\n" + r.id;
  return stableHash(all);
}

}  // namespace slungsim

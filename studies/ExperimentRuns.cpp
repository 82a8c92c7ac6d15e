#include "studies/Experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string_view>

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

namespace {

/// 64-bit FNV-1a fed piece by piece, with MurmurHash3's finaliser on output.
class StableHasher {
 public:
  void add(std::string_view text) {
    for (unsigned char c : text) {
      h_ ^= c;
      h_ *= 0x100000001b3ULL;
    }
  }
  std::uint64_t value() const {
    // FNV-1a alone changes few output bits for a change near the end (ids of neighbouring runs
    // would look alike); MurmurHash3's finaliser spreads them.
    std::uint64_t h = h_;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    h ^= h >> 33;
    return h;
  }
  std::string hex() const {
    char out[17];
    std::snprintf(out, sizeof(out), "%016llx", static_cast<unsigned long long>(value()));
    return out;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace

std::string stableHash(const std::string& text) {
  StableHasher h;
  h.add(text);
  return h.hex();
}

namespace {

/// Draws in [0, 1) from the top 53 bits: the same numbers on every platform, which the
/// standard distributions do not promise.
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// One draw of `r` as a number: the value, or for a choice the index of the value chosen.
double drawValue(const RandomKey& r, std::mt19937_64& rng) {
  constexpr double kTwoPi = 6.283185307179586476925;
  switch (r.kind) {
    case RandomKey::Kind::Uniform:
      return r.a + (r.b - r.a) * unit(rng);
    case RandomKey::Kind::LogUniform:
      return std::exp(std::log(r.a) + (std::log(r.b) - std::log(r.a)) * unit(rng));
    case RandomKey::Kind::Normal: {
      const double u1 = unit(rng), u2 = unit(rng);  // Box-Muller
      return r.a + r.b * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2);
    }
    case RandomKey::Kind::Choice: {
      const auto n = r.choices.size();
      return static_cast<double>(std::min(n - 1, static_cast<std::size_t>(unit(rng) * n)));
    }
  }
  return 0.0;
}

}  // namespace

RunList::RunList(const Experiment& e) : e_(&e) {
  for (const SweptKey& k : e.grid) dim_sizes_.push_back(k.values.size());
  for (const auto& group : e.zip) dim_sizes_.push_back(group.front().values.size());
  if (e.random_count > 0) {
    dim_sizes_.push_back(static_cast<std::size_t>(e.random_count));
    std::mt19937_64 rng(e.random_seed);
    for (std::size_t j = 0; j < static_cast<std::size_t>(e.random_count); ++j) {
      if (j % kDrawBlock == 0) checkpoints_.push_back(rng);
      for (const RandomKey& r : e.random) (void)drawValue(r, rng);
    }
  }
  replicates_ = std::max<std::size_t>(1, e.seeds.size());
  size_ = replicates_;
  for (std::size_t n : dim_sizes_) size_ *= n;  // bounded by the loader (kMaxRuns)
}

std::vector<double> RunList::drawValues(std::size_t j) const {
  const std::size_t keys = e_->random.size(), block = j / kDrawBlock;
  const std::lock_guard<std::mutex> lock(cache_mutex_);
  if (block != cached_block_) {
    std::mt19937_64 rng = checkpoints_.at(block);
    const std::size_t n =
        std::min(kDrawBlock, static_cast<std::size_t>(e_->random_count) - block * kDrawBlock);
    cached_draws_.resize(n * keys);
    for (std::size_t d = 0; d < n * keys; ++d) {
      cached_draws_[d] = drawValue(e_->random[d % keys], rng);
    }
    cached_block_ = block;
  }
  const auto first = cached_draws_.begin() + static_cast<std::ptrdiff_t>((j % kDrawBlock) * keys);
  return {first, first + static_cast<std::ptrdiff_t>(keys)};
}

std::string RunList::drawText(std::size_t key, double value) const {
  const RandomKey& r = e_->random[key];
  if (r.kind == RandomKey::Kind::Choice) return r.choices[static_cast<std::size_t>(value)];
  return formatNumber(value);
}

SweepRun RunList::at(std::size_t index) const {
  if (index >= size_)
    throw std::out_of_range("run " + std::to_string(index) + " of " + std::to_string(size_));
  const Experiment& e = *e_;
  std::vector<std::size_t> digit(dim_sizes_.size());
  std::size_t point = index / replicates_;
  for (std::size_t d = dim_sizes_.size(); d-- > 0;) {
    digit[d] = point % dim_sizes_[d];
    point /= dim_sizes_[d];
  }
  SweepRun run;
  run.index = index;
  std::size_t d = 0;
  for (const SweptKey& k : e.grid) run.values.emplace_back(k.key, k.values[digit[d++]]);
  for (const auto& group : e.zip) {
    for (const SweptKey& k : group) run.values.emplace_back(k.key, k.values[digit[d]]);
    ++d;
  }
  if (e.random_count > 0) {
    const std::vector<double> draws = drawValues(digit[d]);
    for (std::size_t k = 0; k < draws.size(); ++k) {
      run.values.emplace_back(e.random[k].key, drawText(k, draws[k]));
    }
  }
  run.overrides = e.fixed_set;
  for (const auto& [key, value] : run.values) run.overrides.push_back(key + "=" + value);
  if (!e.seeds.empty()) {
    run.has_seed = true;
    run.seed = e.seeds[index % replicates_];
    run.overrides.push_back("seed=" + std::to_string(run.seed));
  }
  StableHasher id;
  id.add(e.base);
  for (const std::string& o : run.overrides) {
    id.add("\n");
    id.add(o);
  }
  run.id = id.hex();
  return run;
}

std::optional<std::pair<std::size_t, std::size_t>> RunList::firstRepeatedRun() const {
  const std::size_t count = static_cast<std::size_t>(std::max(0, e_->random_count));
  if (count < 2) return std::nullopt;
  // Draws are equal when their texts are: hash each draw's texts, sort, and compare the texts
  // of equal hashes (a 64-bit collision of different draws is then no false alarm).
  auto texts = [&](std::size_t j) {
    std::vector<std::string> t;
    const std::vector<double> v = drawValues(j);
    for (std::size_t k = 0; k < v.size(); ++k) t.push_back(drawText(k, v[k]));
    return t;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> hashed;
  hashed.reserve(count);
  for (std::size_t j = 0; j < count; ++j) {
    StableHasher h;
    for (const std::string& t : texts(j)) {
      h.add(t);
      h.add("\n");
    }
    hashed.emplace_back(h.value(), static_cast<std::uint32_t>(j));
  }
  std::sort(hashed.begin(), hashed.end());
  std::optional<std::pair<std::size_t, std::size_t>> first;  // (repeat, earliest) draw indices
  for (std::size_t a = 0; a < hashed.size();) {
    std::size_t b = a + 1;
    while (b < hashed.size() && hashed[b].first == hashed[a].first) ++b;
    // within a group sorted by index: the earliest draw, and the first later one equal to it
    for (std::size_t c = a + 1; c < b; ++c) {
      if (texts(hashed[c].second) != texts(hashed[a].second)) continue;
      if (!first || hashed[c].second < first->first) first = {hashed[c].second, hashed[a].second};
      break;
    }
    a = b;
  }
  if (!first) return std::nullopt;
  // the first grid point and seed: draw j is run j * replicates
  return std::pair{first->first * replicates_, first->second * replicates_};
}

std::vector<SweepRun> expandRuns(const Experiment& e) {
  const RunList list(e);
  std::vector<SweepRun> runs;
  runs.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) runs.push_back(list.at(i));
  return runs;
}

std::string experimentHash(const Experiment& e, const std::vector<SweepRun>& runs) {
  StableHasher h;
  h.add(e.base + (e.keep_telemetry ? "\ntelemetry" : "\nsummary"));
  for (const SweepRun& r : runs) {
    h.add("\n");
    h.add(r.id);
  }
  return h.hex();
}

std::string experimentHash(const RunList& list) {
  const Experiment& e = list.experiment();
  StableHasher h;
  h.add(e.base + (e.keep_telemetry ? "\ntelemetry" : "\nsummary"));
  for (std::size_t i = 0; i < list.size(); ++i) {
    h.add("\n");
    h.add(list.at(i).id);
  }
  return h.hex();
}

}  // namespace slungsim

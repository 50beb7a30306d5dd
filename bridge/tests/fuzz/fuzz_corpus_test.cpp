// Runs the fuzz harness on the checked-in corpus and on deterministic mutations of it, so every
// build (the sanitizer build in CI included) exercises the decoder the way run_fuzz.sh does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "fuzz/fuzz_decoder.hpp"

namespace kiln::bridge {
namespace {

std::vector<std::vector<std::uint8_t>> corpus() {
  std::vector<std::vector<std::uint8_t>> seeds;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(KILN_BRIDGE_FUZZ_CORPUS))) {
    std::ifstream in(e.path(), std::ios::binary);
    seeds.emplace_back(static_cast<std::size_t>(std::filesystem::file_size(e.path())));
    in.read(reinterpret_cast<char*>(seeds.back().data()), static_cast<std::streamsize>(seeds.back().size()));
  }
  return seeds;
}

TEST(FuzzCorpus, EverySeedDecodesWithoutCrashing) {
  const auto seeds = corpus();
  ASSERT_GE(seeds.size(), 10u);
  for (const auto& s : seeds) fuzz::decode_everything(s.data(), s.size());
}

TEST(FuzzCorpus, MutatedSeedsDecodeWithoutCrashing) {
  std::mt19937_64 rng(20261213);
  const auto seeds = corpus();
  for (const auto& seed : seeds) {
    for (int i = 0; i < 3000; ++i) {
      auto s = seed;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !s.empty(); ++e) {
        const std::size_t at = rng() % s.size();
        switch (rng() % 4) {
          case 0: s[at] = static_cast<std::uint8_t>(rng()); break;                         // overwrite a byte
          case 1: s.resize(at); break;                                                     // truncate
          case 2: s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(rng())); break;
          default: s[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;           // flip a bit
        }
      }
      fuzz::decode_everything(s.data(), s.size());
    }
  }
}

}  // namespace
}  // namespace kiln::bridge

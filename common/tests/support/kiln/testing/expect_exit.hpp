#pragma once
// The one check of every process test: the child ends within 10 s, by exit (no signal, no core
// dump), with `code`, and its output contains every word.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kiln/testing/process.hpp"

namespace kiln::testing {

inline void expect_exit(Child& c, int code, const std::vector<std::string>& words = {}) {
  const auto exit = c.wait_for(std::chrono::seconds(10));
  ASSERT_TRUE(exit) << "hang: still running after 10 s\n" << c.log();
  EXPECT_TRUE(exit->exited) << "killed by signal " << exit->signal << (exit->core_dumped ? " (core dumped)" : "") << "\n"
                            << c.log();
  EXPECT_EQ(exit->code, code) << c.log();
  EXPECT_LT(exit->seconds, 10.0);
  const std::string log = c.log();
  for (const auto& w : words) EXPECT_NE(log.find(w), std::string::npos) << "no '" << w << "' in:\n" << log;
}

}  // namespace kiln::testing

#include "kiln/log/logging.hpp"

#include <cstdlib>
#include <memory>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <string>

namespace kiln::log {

void setup(std::string_view process_name, std::string_view level) {
  auto logger = spdlog::stderr_color_mt(std::string(process_name));
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  std::string chosen(level);
  if (const char* env = std::getenv("KILN_LOG_LEVEL")) chosen = env;
  logger->set_level(spdlog::level::from_str(chosen));
  spdlog::set_default_logger(std::move(logger));
}

void warn_if_threads_spin(int threads) {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (threads <= 1 || (policy != nullptr && *policy != '\0')) return;
  spdlog::warn("OMP_WAIT_POLICY is not set: the {} OpenMP threads spin while they wait, which makes runs several "
               "times slower when the cores are shared; start with OMP_WAIT_POLICY=passive (./kiln and the runner "
               "set it)",
               threads);
}

}  // namespace kiln::log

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

}  // namespace kiln::log

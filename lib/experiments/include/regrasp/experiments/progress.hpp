// How long work reports how far it has come: (done, total, what it is doing now), from the calling
// thread. The program shows it on a terminal; a library caller may pass nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace regrasp::experiments {

using ProgressCallback = std::function<void(std::int64_t done, std::int64_t total, const std::string& detail)>;

}  // namespace regrasp::experiments

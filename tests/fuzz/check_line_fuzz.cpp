// Fuzz target: one line of `regrasp check`, answered by both backends, and explained (`regrasp
// explain` reads the same lines). Whatever the bytes, each answer is one line of valid JSON (an
// answer or an error naming the line), never a crash; and what the one-pass reader accepts,
// nlohmann's parser reads the same.
#include <cstdlib>
#include <optional>
#include <nlohmann/json.hpp>
#include <string_view>

#include "fuzz_target.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/io/plain_json.hpp"
#include "regrasp/sampled/sampled_checker.hpp"
#include "same_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const regrasp::sampled::SampledBackend sampled(0.95);
  static const regrasp::exact::ExactBackend exact;
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  // The one-pass reader (plain_json.hpp) accepts only what nlohmann's strict parse reads, as it
  // reads it: else a line's answer would depend on which reader took it.
  if (const std::optional<nlohmann::json> plain = regrasp::read_plain_json(line)) {
    nlohmann::json strict;
    try {
      strict = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      std::abort();
    }
    if (!regrasp::test::same_json(*plain, strict)) std::abort();
  }
  for (const regrasp::Backend* backend :
       {static_cast<const regrasp::Backend*>(&sampled), static_cast<const regrasp::Backend*>(&exact)}) {
    regrasp::Oracle oracle(*backend);
    for (const regrasp::Oracle::Line& answer : {oracle.answer_line(line, 1), oracle.explain_line(line, 1)}) {
      // The answer line must itself be JSON, one line, with a verdict or an error.
      if (answer.text.find('\n') != std::string::npos) std::abort();
      const nlohmann::json parsed = nlohmann::json::parse(answer.text);
      if (!parsed.is_object() || (parsed.contains("error") != answer.error)) std::abort();
    }
  }
  return 0;
}

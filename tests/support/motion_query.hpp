// Library motions as the oracle's queries, for the independent re-checker (tests/recheck/): the
// unit tests build their motions with the library, and the re-checker must see only what a user
// of the oracle would send and get back.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "recheck.hpp"
#include "regrasp/decide/answers.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp::test {

/// The query of the regrasp `m`: the problem's vertices and radius as specified, the motion's
/// ends (finger i from start()[i] to end()[i], mapping `given`), its interpolation, the method
/// and the order. The re-checker builds the travels, stages and instants from it itself.
nlohmann::json motion_query(const Problem& p, const RegraspMotion& m, Method method, const std::optional<Order>& order);
/// The same query as the re-checker reads it.
recheck::Query recheck_query(const Problem& p, const RegraspMotion& m, Method method,
                             const std::optional<Order>& order);

/// An answer of the exact backend about `m` (parallel when `order` is empty, else sequential
/// in that order), re-checked independently: "" when it holds, else what does not.
std::string recheck_answer(const Problem& p, const RegraspMotion& m, const RegraspAnswer& a,
                           const std::optional<Order>& order);
/// An answer over all 24 orders, re-checked independently.
std::string recheck_answer(const Problem& p, const RegraspMotion& m, const SequentialAnswer& a);

}  // namespace regrasp::test

// The oracle in JSON: one query object in, one answer object out (the lines of `regrasp check`;
// docs/cli.md gives the schema). Grasp and regrasp queries, fingers as parameters or exact
// contacts, polygons given or built in.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "regrasp/decide/checker.hpp"
#include "regrasp/io/json_lines.hpp"
#include "regrasp/io/json_sink.hpp"
#include "regrasp/io/problem_cache.hpp"

namespace regrasp {

/// What one oracle may spend (docs/cli.md, "Input limits"; `check --cache-bytes`, `--max-digits`).
struct OracleLimits {
  /// The problems kept between queries, with their checkers (ProblemCache): about 1 GiB.
  std::size_t cache_bytes = std::size_t{1} << 30;
  /// The decimal digits of one exact number in a query (numerator and denominator, and an
  /// exponent's worth of zeros): time grows with their square. The default holds any double
  /// written exactly (at most 1,825) with room to spare.
  std::size_t max_digits = 4000;
};

/// A query's problem: `polygon` a built-in name ("P1"–"P4", "L", "U", "star", "comb"), [[x, y], …]
/// or {"vertices": …};
/// `radius` r or {"factor": K} (r = d_P / K). InputError naming the field otherwise, and when the
/// vertices' common denominator — the vertex mean's, the centre of rotation — would have more than
/// `max_digits` digits (common_denominator_digits: the model's numbers grow with it).
Problem problem_from_json(const nlohmann::json& polygon, const nlohmann::json& radius,
                          std::size_t max_digits = OracleLimits{}.max_digits);

/// Answers queries with one backend, binding a checker to each problem it is asked about.
/// Not safe to share between threads (it keeps the problems it has met); use one per thread.
class Oracle {
 public:
  /// `sd`: the sample distance of motions (move queries, regrasps among obstacles) for a backend
  /// that samples them (docs/model.md §10); InputError unless positive and finite.
  explicit Oracle(const Backend& backend, double sd = 0.1, OracleLimits limits = {});
  /// The answer to one query: {"id", "backend", "verdict", ...}. A query that cannot be
  /// answered throws InputError (or nlohmann::json::exception for a field of the wrong type).
  nlohmann::json answer(const nlohmann::json& query);
  /// The same answer written into `out` (as text for a line, say); throws as answer() does, with
  /// what was written left unused.
  void answer_into(const nlohmann::json& query, JsonSink& out);

  /// One line of `regrasp check`, answered by answer_json_line (json_lines.hpp): never throws,
  /// whatever goes wrong on one line is that line's error, and the next line is answered afresh.
  using Line = LineAnswer;
  /// A line that runs out of memory while problems are kept is answered once more with none
  /// kept (ProblemCache::clear) before its error is given.
  Line answer_line(std::string_view line, std::int64_t number);

  /// `regrasp explain` (docs/cli.md): the quantities of one state — a grasp query's, or a
  /// regrasp query's at its field `t` (in stage `stage` of a sequential regrasp in an `order`;
  /// without `t`, at its witness's instant) — as the checker's StateReport, with the mapping's
  /// 24 candidates and the query's own answer. Throws as answer() does.
  nlohmann::json explain(const nlohmann::json& query);
  /// One line of `regrasp explain`, as answer_line is one of `check`.
  Line explain_line(std::string_view line, std::int64_t number);

  /// The bytes of the problems kept now (at most the limit's, but for one in use).
  std::size_t cached_bytes() const { return problems_.bytes(); }
  /// How many problems are kept now.
  std::size_t cached_problems() const { return problems_.size(); }

 private:
  using Bound = BoundProblem;  // motions at the oracle's sd
  /// The kept problem of a query's polygon and radius (by their JSON text), built if new.
  ProblemCache::Entry& entry(const nlohmann::json& polygon, const nlohmann::json& radius);
  const Bound& bound(const nlohmann::json& polygon, const nlohmann::json& radius) {
    return entry(polygon, radius).bound;
  }
  /// answer() once the query's fields are checked: `query` its kind.
  void answer_checked(const nlohmann::json& q, const std::string& query, const Bound& bound, JsonSink& out);
  /// A line answered by `respond`, once more with nothing kept if it ran out of memory.
  Line line(std::string_view text, std::int64_t number, const SinkResponder& respond);

  /// explain() of a grasp query (`plain`: the query without explain's own fields), and of a
  /// regrasp query at its "t".
  nlohmann::json explain_grasp(const nlohmann::json& q, const nlohmann::json& plain);
  nlohmann::json explain_regrasp(const nlohmann::json& q, const nlohmann::json& plain);
  /// A regrasp query without "t" (a scorecard's line as it is) at its witness's instant: the
  /// witness's exact t and stage, and for a sequential regrasp in every order its order.
  /// InputError for a regrasp that has no witness.
  nlohmann::json at_witness(const nlohmann::json& q, const nlohmann::json& plain);
  /// A motion's answer: {"verdict", "witness" | "certificate" | "degenerate"}.
  static nlohmann::json motion_answer(const MotionValidator& motions, const Environment& environment,
                                      const BodyMotion& motion);
  /// A motion's answer from its clearance and certificate, as motion_answer gives it.
  static nlohmann::json motion_json(const MotionClearance& m, const MotionCertificate& certificate);
  /// The fields a "move" query writes into its answer `out`, and a "regrasp" query's.
  static void answer_move(const nlohmann::json& q, const MotionValidator& motions, JsonSink& out);
  static void answer_regrasp(const nlohmann::json& q, const Bound& bound, JsonSink& out);
  /// A sequential regrasp's valid orders among obstacles: each order's collision answer, all
  /// decided together; the answer's verdict and valid orders keep the collision-free ones.
  static void answer_orders(const MotionValidator& motions, const Environment& environment, const Placement& placement,
                            const RegraspMotion& motion, const SequentialAnswer& a, JsonSink& out);

  const Backend& backend_;
  double sd_;
  OracleLimits limits_;
  ProblemCache problems_;
};

}  // namespace regrasp

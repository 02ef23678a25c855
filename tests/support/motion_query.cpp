#include "motion_query.hpp"

#include "regrasp/io/answer_json.hpp"
#include "regrasp/io/json_format.hpp"

namespace regrasp::test {

nlohmann::json motion_query(const Problem& p, const RegraspMotion& m, Method method,
                            const std::optional<Order>& order) {
  const nlohmann::json radius = p.radius_spec.is_relative()
                                    ? nlohmann::json{{"factor", to_string(p.radius_spec.value())}}
                                    : nlohmann::json(to_string(p.radius_spec.value()));
  nlohmann::json q{{"polygon", vertices_to_json(p.polygon.exact_vertices())},
                   {"radius", radius},
                   {"query", "regrasp"},
                   {"method", to_string(method)},
                   {"from", grasp_to_json(m.start())},
                   {"to", grasp_to_json(m.end())},
                   {"mapping", "given"},
                   {"interpolation", to_string(m.interpolation)}};
  if (order) q["order"] = *order;
  return q;
}

recheck::Query recheck_query(const Problem& p, const RegraspMotion& m, Method method,
                             const std::optional<Order>& order) {
  return recheck::read_query(motion_query(p, m, method, order));
}

std::string recheck_answer(const Problem& p, const RegraspMotion& m, const RegraspAnswer& a,
                           const std::optional<Order>& order) {
  nlohmann::json answer{{"verdict", to_string(a.verdict)}, {"mapping", Permutation{0, 1, 2, 3}}};
  add_proof_to_json(answer, a);
  return recheck::check_answer(recheck_query(p, m, order ? Method::sequential : Method::parallel, order), answer);
}

std::string recheck_answer(const Problem& p, const RegraspMotion& m, const SequentialAnswer& a) {
  nlohmann::json answer{
      {"verdict", to_string(a.verdict)}, {"mapping", Permutation{0, 1, 2, 3}}, {"valid_orders", a.valid_orders}};
  add_proof_to_json(answer, a);
  return recheck::check_answer(recheck_query(p, m, Method::sequential, std::nullopt), answer);
}

}  // namespace regrasp::test

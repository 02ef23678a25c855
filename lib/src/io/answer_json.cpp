#include "regrasp/io/answer_json.hpp"

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

using nlohmann::json;

json witness_to_json(const Witness& w) {
  json out{{"stage", w.stage}, {"t", w.t}, {"t_exact", w.t_exact}, {"reason", to_string(w.reason)}};
  if (w.reason == FailureReason::form_closure)
    out["cofactor"] = w.cofactor;
  else
    out["fingers"] = w.fingers;
  if (w.order) out["order"] = *w.order;
  if (!w.enclosure.empty()) {
    out["enclosure"] = w.enclosure;
    out["precision"] = w.precision;
  }
  return out;
}

json certificate_to_json(const Certificate& c) {
  json stages = json::array();
  for (const CertifiedStage& s : c.stages) {
    json ranges = json::array();
    for (const auto& r : s.ranges) ranges.push_back({to_string(Rational(r[0])), to_string(Rational(r[1]))});
    stages.push_back({{"stage", s.stage}, {"cofactor_sign", s.cofactor_sign}, {"distances", "above 2r"},
                      {"precision", s.precision}, {"ranges", ranges}});
  }
  json out{{"stages", stages}};
  if (c.order) out["order"] = *c.order;
  return out;
}

json degeneracy_to_json(const Degeneracy& d) {
  json out{{"stage", d.stage}, {"t_range", {d.t0, d.t1}}, {"condition", d.condition}, {"precision", d.precision},
           {"enclosure", d.enclosure}};
  if (d.order) out["order"] = *d.order;
  out["zero_nearby"] = d.nearby_finger < 0 ? json()
                                           : json{{"finger", d.nearby_finger}, {"within", "2^-" + std::to_string(d.nearby_bits)}};
  return out;
}

namespace {

// The certified backend's extra fields, the same for every kind of regrasp answer.
template <class Answer>
void add_proof(json& out, const Answer& a) {
  if (a.witness) out["witness"] = witness_to_json(*a.witness);
  if (a.certificate) out["certificate"] = certificate_to_json(*a.certificate);
  if (a.degeneracy) out["degenerate"] = degeneracy_to_json(*a.degeneracy);
}

}  // namespace

void add_proof_to_json(json& out, const RegraspAnswer& a) { add_proof(out, a); }
void add_proof_to_json(json& out, const SequentialAnswer& a) { add_proof(out, a); }

void add_grasp_answer_to_json(json& out, const GraspAnswer& a) {
  out["verdict"] = to_string(a.verdict);
  out["form_closure"] = a.form_closure_decided ? json(a.form_closure) : json();
  out["feasible"] = a.feasible_decided ? json(a.feasible) : json();
  if (a.degeneracy) out["degenerate"] = degeneracy_to_json(*a.degeneracy);
  if (a.failing_cofactor >= 0) out["failing_cofactor"] = a.failing_cofactor;
  if (a.overlapping_pair >= 0) out["overlapping_fingers"] = kFingerPairs[a.overlapping_pair];
}

}  // namespace regrasp

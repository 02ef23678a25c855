#include "regrasp/io/answer_json.hpp"

#include <algorithm>
#include <limits>

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

using nlohmann::json;

namespace {

// A state with more than four wrenches (docs/model.md §3): every finger's number of contacts, and
// the separating pair when there is one; nothing for four wrenches.
void add_contact_wrenches(json& out, const ContactWrenches& w) {
  if (!w.many()) return;
  out["contacts"] = w.contacts;
  if (w.separating_pair[0] >= 0) out["separating_pair"] = w.separating_pair;
}

}  // namespace

json witness_to_json(const Witness& w) {
  std::string t_exact =
      w.sample ? std::to_string((*w.sample)[0]) + "/" + std::to_string((*w.sample)[1]) : to_string(w.t_exact);
  json out = json::object();
  out["stage"] = w.stage;
  out["t"] = w.t;
  out["t_exact"] = std::move(t_exact);
  out["reason"] = to_string(w.reason);
  if (w.reason != FailureReason::form_closure)
    out["fingers"] = w.fingers;
  else if (!w.wrenches.many())
    out["cofactor"] = w.cofactor;
  add_contact_wrenches(out, w.wrenches);
  if (w.order) out["order"] = *w.order;
  if (!w.enclosure.empty()) {
    out["enclosure"] = w.enclosure.text();
    out["precision"] = w.precision;
  }
  if (w.sign_change)
    out["sign_change"] = {{"t_exact", to_string(w.sign_change->t_exact)},
                          {"sign", w.sign_change->sign},
                          {"enclosure", w.sign_change->enclosure.text()},
                          {"precision", w.sign_change->precision}};
  if (w.root_of) {
    json polynomial = json::array();
    for (const Rational& c : w.root_of->polynomial) polynomial.push_back(to_string(c));
    out["root_of"] = {{"polynomial", polynomial}, {"interval", {to_string(w.root_of->lo), to_string(w.root_of->hi)}}};
  }
  return out;
}

json certificate_to_json(const Certificate& c) {
  json stages = json::array();
  for (const CertifiedStage& s : c.stages) {
    // Built field by field and moved in: nlohmann's initializer lists copy every value.
    json ranges = json::array();
    const auto range = [&](std::string lo, std::string hi) {
      json r = json::array();
      r.push_back(std::move(lo));
      r.push_back(std::move(hi));
      ranges.push_back(std::move(r));
    };
    if (!s.exact_ranges.empty())
      for (const auto& r : s.exact_ranges) range(to_string(r[0]), to_string(r[1]));
    else
      for (const auto& r : s.ranges) range(to_string(Rational(r[0])), to_string(Rational(r[1])));
    json stage = json::object();
    stage["stage"] = s.stage;
    stage["cofactor_sign"] = s.cofactor_sign;
    stage["distances"] = "above 2r";
    stage["precision"] = s.precision;
    stage["ranges"] = std::move(ranges);
    if (s.across_notch) stage["across_notch"] = true;
    stages.push_back(std::move(stage));
  }
  json out = json::object();
  out["stages"] = std::move(stages);
  if (c.order) out["order"] = *c.order;
  return out;
}

std::string condition_text(Condition c) {
  if (is_cofactor(c)) return "cofactor " + std::to_string(cofactor_of(c));
  const auto pair = fingers_of(c);
  return "fingers " + std::to_string(pair[0]) + "," + std::to_string(pair[1]);
}

json degeneracy_to_json(const Degeneracy& d) {
  const std::string condition = d.condition            ? condition_text(*d.condition)
                                : d.all_cofactors_flip ? "all four cofactors change sign at one instant"
                                : d.at_notch           ? "form closure where a finger may be at a notch"
                                                       : "";
  json out{{"stage", d.stage},
           {"t_range", {to_string(d.t0), to_string(d.t1)}},
           {"condition", condition},
           {"precision", d.precision},
           {"enclosure", d.enclosure.text()}};
  if (d.order) out["order"] = *d.order;
  out["zero_nearby"] = d.nearby_finger < 0
                           ? json()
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
  add_contact_wrenches(out, a.wrenches);
}

std::string unsettled_text(const ContinuousExtent& e) {
  switch (e.why) {
    case Unsettled::evaluations:
      return "more than " + std::to_string(e.limit) + " clearance evaluations";
    case Unsettled::pair_evaluations:
      return "more than " + std::to_string(e.limit) + " clearance evaluations of one part against one target";
    case Unsettled::tangency:
      return "a part comes closer to a target than the enclosures can tell (a tangency?)";
    case Unsettled::touch_at_start:
      return "the body touches a target at t = 0 to within the enclosures";
    case Unsettled::none:
      break;
  }
  return "";
}

void add_motion_answer_to_json(json& out, const MotionClearance& m, const MotionCertificate* certificate) {
  if (m.clearance == Clearance::collides) {
    json w{{"t", m.t}, {"reason", "collision"}, {"part", m.answer.part < 0 ? "polygon" : "finger"}};
    if (m.answer.part >= 0) w["finger"] = m.answer.part;
    w["obstacle"] = m.answer.obstacle < 0 ? json("bounds") : json(m.answer.obstacle);
    if (m.stage >= 0) w["stage"] = m.stage, w["stage_t"] = m.stage_t;
    if (m.continuous)
      w["first_contact"] = {m.continuous->free_until, m.t};
    else
      w["sample"] = m.at;
    if (m.t_exact) w["t_exact"] = to_string(*m.t_exact);
    out["witness"] = w;
  } else if (m.clearance == Clearance::undecided) {
    const json d = m.continuous ? json{{"open", {m.continuous->open_from, m.continuous->open_to}},
                                       {"reason", unsettled_text(*m.continuous)}}
                                : json{{"sample", m.at}, {"t", m.t}, {"reason", "a sample could not be decided"}};
    out["degenerate"] = d;
  } else if (m.continuous && certificate) {
    json clearances = json::array();
    // The least clearance or gap shown (a swept pair shown apart without a bound adds none; 0
    // when none is).
    double least = std::numeric_limits<double>::infinity();
    for (const ClearanceCheck& c : certificate->checks) {
      least = std::min(least, c.clearance);
      clearances.push_back({c.t, c.until, c.target, c.part, c.clearance, c.speed});
    }
    for (const SweptCheck& c : certificate->swept)
      if (c.gap > 0) least = std::min(least, c.gap);
    // A separation's gap along n, over |n|, bounds the distance too (rounded down a little).
    for (const SeparationCheck& c : certificate->separations)
      least = std::min(least, c.gap / std::hypot(c.n[0], c.n[1]) * (1 - 0x1p-40));
    if (least == std::numeric_limits<double>::infinity()) least = 0;
    out["certificate"] = {
        {"checks", certificate->checks.size()}, {"least_clearance", least}, {"clearances", clearances}};
    if (!certificate->swept.empty()) {
      json swept = json::array();
      for (const SweptCheck& c : certificate->swept) swept.push_back({c.t, c.until, c.target, c.part, c.gap});
      out["certificate"]["swept"] = swept;
    }
    if (certificate->out_of_reach > 0) {
      out["certificate"]["reach"] = certificate->reach;
      out["certificate"]["out_of_reach"] = certificate->out_of_reach;
    }
    if (!certificate->separations.empty()) {
      json separations = json::array();
      for (const SeparationCheck& c : certificate->separations)
        separations.push_back({c.t, c.until, c.target, c.part, c.gap, c.speed, c.n[0], c.n[1]});
      out["certificate"]["separations"] = separations;
    }
  }
}

json quality_to_json(const GraspQuality& q) {
  return {{"epsilon", q.epsilon.value()},
          {"lower", q.epsilon.lower},
          {"upper", q.epsilon.upper},
          {"precision", q.precision}};
}

json quality_to_json(const MotionQuality& q) {
  return {{"epsilon_min", q.least.value()},
          {"lower", q.least.lower},
          {"upper", q.least.upper},
          {"stage", q.stage},
          {"t", q.t},
          {"t_exact", to_string(q.t_exact)},
          {"form_closure_lost", q.form_closure_lost},
          {"converged", q.converged},
          {"enclosures", q.enclosures}};
}

}  // namespace regrasp

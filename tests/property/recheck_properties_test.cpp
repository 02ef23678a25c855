// Every exact answer re-checks independently (tests/recheck/), touches at two radii, grazes of a
// boundary, fingers sent past each other and regrasps across vertices included. Each property runs
// under the CTest label `property` with a fixed seed (RC_PARAMS in tests/CMakeLists.txt);
// property_support.hpp holds what they share, docs/testing.md lists them.
#include "property_support.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp {
namespace {

// 3. Every exact answer re-checks independently: witnesses at their exact instant (and in
// double: a witness's state is not valid there, but for the band), certificates on every
// range; parallel and sequential, one order or all 24, both mapping rules and interpolations.
// For all 24 orders, an order asked alone agrees with the set of valid orders.
TEST(BackendProperties, ExactAnswersRecheckIndependently) {
  check_reaching({"exact valid", "exact invalid"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    RC_TAG(c.kind);
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    const Grasp a = test::valid_grasp(exact), b = test::partner_grasp(exact, a);
    const Method method = *rc::gen::element(Method::parallel, Method::sequential);
    const bool one_order = method == Method::sequential && *rc::gen::arbitrary<bool>();
    const std::optional<Order> order =
        one_order ? std::optional<Order>(*rc::gen::elementOf(all_permutations())) : std::nullopt;
    const MappingRule rule = *rc::gen::element(MappingRule::given, MappingRule::thesis);
    const Interpolation interpolation = *rc::gen::element(Interpolation::shortest, Interpolation::direct);
    const nlohmann::json q = regrasp_query(c, a, b, method, order, rule, interpolation);
    const nlohmann::json answer = exact_oracle_answer(q);
    RC_TAG(std::string(to_string(method)) +
           (method == Method::sequential ? (one_order ? ", one order" : ", all orders") : ""));
    reached("exact valid", answer["verdict"] == "valid");
    reached("exact invalid", answer["verdict"] == "invalid");
    assert_rechecks(q, answer);
    if (answer["verdict"] == "invalid" && !order) {
      // The witness's state in double: not valid, but for the band.
      const RegraspMotion m = RegraspMotion::make(a, b, answer["mapping"].get<Permutation>(), interpolation);
      const nlohmann::json& w = answer["witness"];
      const Stage stage = method == Method::parallel
                              ? parallel_stage(m)
                              : sequential_stages(m, w["order"].get<Order>())[w["stage"].get<std::size_t>()];
      const DoubleState d = double_state(p, state_at(stage, w["t"].get<double>()));
      RC_ASSERT(!d.valid || d.in_band);
    }
    if (method == Method::sequential && !order) {
      const auto valid = answer["valid_orders"].get<std::vector<Order>>();
      {
        const Order o = *rc::gen::elementOf(all_permutations());
        const nlohmann::json one = regrasp_query(c, a, b, method, o, rule, interpolation);
        const nlohmann::json single = exact_oracle_answer(one);
        assert_rechecks(one, single);
        if (single["verdict"] != "degenerate" && answer["verdict"] != "degenerate")
          RC_ASSERT((single["verdict"] == "valid") == (std::find(valid.begin(), valid.end(), o) != valid.end()));
      }
    }
  });
}

// Degenerate-targeting: a regrasp that ends with two fingers 2r(1 ± 10⁻⁹) apart. Finger i of a
// valid grasp slides towards its neighbour j (which stands) to where, by bisection in double,
// their centres are that far apart: just feasible or just overlapping at t = 1, far inside the
// degeneracy band of a sampled check yet a thousand times its rounding. The exact backend must
// decide it (overlapping: `invalid`, with a witness) and its answer must re-check; both sides are
// reached (asserted).
TEST(BackendProperties, RegraspsEndingAtTwoRadiiAreDecided) {
  check_reaching({"ends overlapping", "ends apart"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    const Grasp a = test::valid_grasp(exact);
    const int i = test::uniform(0, 4);
    const bool overlap = *rc::gen::arbitrary<bool>();
    const std::optional<Grasp> end =
        test::ending_at_separation(p, a, i, test::next_finger(a, i), overlap ? 1 - 1e-9 : 1 + 1e-9);
    if (!end) RC_DISCARD("the two fingers start too close");
    const Grasp& b = *end;
    const nlohmann::json q =
        regrasp_query(c, a, b, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    const nlohmann::json answer = exact_oracle_answer(q);
    reached("ends overlapping", overlap);
    reached("ends apart", !overlap);
    RC_ASSERT(answer["verdict"] != "degenerate");
    if (overlap) RC_ASSERT(answer["verdict"] == "invalid");
    assert_rechecks(q, answer, 60);
  });
}

// Degenerate-targeting: parallel regrasps that graze a boundary strictly inside the motion
// (tests/support/boundary_cases.hpp). One finger's end is moved so that a separation or a
// cofactor comes within 10⁻⁹ of zero (relative to its scale) and turns back ("just clear"), or
// crosses it for an interval of about 10⁻⁵ in t ("just through"). The exact backend decides
// every one (the margin is far above its resolution: never `degenerate`), a crossing is
// `invalid`, every answer re-checks, and sampling at o = 0.95 misses such a loss (the thesis's
// Figure 3.4 failure; reaching it is asserted, so that the cases are as hard as claimed).
TEST(BackendProperties, RegraspsGrazingABoundaryMidMotionAreDecided) {
  const std::vector<std::string> sides{"separation just clear", "separation just through", "cofactor just clear",
                                       "cofactor just through"};
  std::vector<std::string> classes = sides;
  classes.push_back("sampling misses a loss");
  check_reaching(classes, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    RC_TAG(c.kind);
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    // Far partners: a long motion, along which a cofactor has an interior least value.
    const Grasp a = test::valid_grasp(exact), b = test::valid_grasp(exact);
    const auto kind = *rc::gen::element(test::Condition::Kind::cofactor, test::Condition::Kind::separation);
    const bool through = *rc::gen::arbitrary<bool>();
    const std::optional<test::Graze> graze = test::grazing_mid_motion(p, a, b, kind, through ? -1e-9 : 1e-9);
    RC_CLASSIFY(!graze, "no graze found");
    if (!graze) return;
    const std::string side = graze->condition.name() + (through ? " just through" : " just clear");
    for (const std::string& name : sides) reached(name, name == side);
    const nlohmann::json q = regrasp_query(c, graze->from, graze->to, Method::parallel, std::nullopt,
                                           MappingRule::given, Interpolation::shortest);
    const nlohmann::json answer = exact_oracle_answer(q);
    RC_ASSERT(answer["verdict"] != "degenerate");
    if (through) {
      RC_ASSERT(answer["verdict"] == "invalid");
      const RegraspMotion m = RegraspMotion::make(graze->from, graze->to, {0, 1, 2, 3}, Interpolation::shortest);
      reached("sampling misses a loss", sampled::SampledChecker(p, 0.95).check_parallel(m).verdict == Verdict::valid);
    }
    assert_rechecks(q, answer, 60);
  });
}

// Degenerate-targeting: fingers sent past each other (docs/model.md §4: a swap passes through equal
// parameters, where the centres coincide). Two neighbouring fingers of a valid grasp exchange
// places (mapping given, the shorter way: they move towards each other and cross): both ends
// are the same valid configuration, yet every such regrasp is invalid, with a witness that
// re-checks.
RC_GTEST_PROP(BackendProperties, FingersSentPastEachOtherAreInvalid, ()) {
  const test::ProblemCase c = *test::problems();
  const Problem p = c.problem();
  const exact::ExactChecker exact(p);
  const Grasp from = test::valid_grasp(exact);
  const int i = test::uniform(0, 4), j = (i + 1) % 4;
  Grasp to = from;
  to[i] = from[j];
  to[j] = from[i];
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer e = exact.check_parallel(m);
  RC_TAG(p.boundary.feature_at(from[i].parameter().value) == p.boundary.feature_at(from[j].parameter().value)
             ? "one feature"
             : "two features");
  RC_ASSERT(e.verdict == Verdict::invalid);
  const std::string why = test::recheck_answer(p, m, e, std::nullopt);
  if (!why.empty()) RC_FAIL(why);
}

// Degenerate-targeting: regrasps between exact contacts on random rectangles (rational centres)
// re-check exactly, witnesses at their exact instant, certificates at 17 exact instants.
TEST(BackendProperties, RegraspsBetweenExactContactsRecheckExactly) {
  check_reaching({"valid", "invalid"}, [&](Reached& reached) {
    const long w = test::uniform(1, 9), h = test::uniform(1, 9);
    const Problem p(Polygon({{Rational(0), Rational(0)},
                             {Rational(w), Rational(0)},
                             {Rational(w), Rational(h)},
                             {Rational(0), Rational(h)}}),
                    FingerRadius::absolute(ratio(1, test::uniform(5, 40))));
    Grasp from, to;
    // Mostly one finger per edge (a rectangle's form closure needs all four edges).
    const bool spread = test::uniform(0, 4) != 0;
    for (int i = 0; i < 4; ++i) {
      const long e = spread ? i : test::uniform(0, 4);
      from[i] = FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 33), 32), "from");
      to[i] = *rc::gen::arbitrary<bool>()
                  ? from[i]
                  : FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 33), 32), "to");
    }
    const bool parallel = *rc::gen::arbitrary<bool>();
    const std::optional<Order> order =
        parallel ? std::nullopt : std::optional<Order>(*rc::gen::elementOf(all_permutations()));
    const test::ProblemCase c{p.polygon.exact_vertices(), p.radius_spec, "rectangle"};
    const nlohmann::json q = regrasp_query(c, from, to, parallel ? Method::parallel : Method::sequential, order,
                                           MappingRule::given, Interpolation::shortest);
    const nlohmann::json a = exact_oracle_answer(q);
    RC_ASSERT(a["verdict"] != "degenerate");
    reached("valid", a["verdict"] == "valid");
    reached("invalid", a["verdict"] == "invalid");
    assert_rechecks(q, a);
    if (a["verdict"] == "invalid") return;
    // And at 17 exact instants of every stage, in rational arithmetic.
    const recheck::Query rq = recheck::read_query(q);
    for (const nlohmann::json& s : a["certificate"]["stages"])
      for (int k = 0; k <= 16; ++k) {
        const auto v = recheck::exact_contact_conditions(rq, order, s["stage"].get<int>(), recheck::Q(k, 16));
        for (int j = 0; j < 4; ++j) RC_ASSERT(sgn(v[j]) == s["cofactor_sign"].get<int>());
        for (int j = 4; j < 10; ++j) RC_ASSERT(sgn(v[j]) > 0);
      }
  });
}

// Whether a finger's route from `from` to `to` and its route back go the same way round: an
// exact half-turn tie (counter-clockwise both ways), so the regrasp backwards is another path.
bool a_route_ties(const Problem& p, const Grasp& from, const Grasp& to) {
  const RegraspMotion ahead = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  const RegraspMotion back = RegraspMotion::make(to, from, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  for (int i = 0; i < 4; ++i)
    if (ahead.fingers[i].route && back.fingers[i].route &&
        ahead.fingers[i].route->counter_clockwise == back.fingers[i].route->counter_clockwise)
      return true;
  return false;
}

// Sequential regrasps between exact contacts across vertices (docs/model.md §6, routes) on a
// triangle, two quadrilaterals and a pentagon at random radii: the fingers on the edges in turn
// (two on one edge of the triangle), one or two of them sent round a corner onto the next or the
// previous edge (or, now and then, to a vertex contact of that corner, its direction the sum of
// the two edges' outward normals). Never degenerate; every answer re-checks along the
// re-checker's own routes; an order asked alone agrees with the set of valid orders; and the
// regrasp run backwards (the order reversed) has the same verdict unless a route is an exact
// half-turn tie (which goes counter-clockwise both ways, so the paths differ).
TEST(BackendProperties, SequentialRegraspsAcrossVerticesAreDecidedAndRecheck) {
  const std::vector<std::vector<std::array<long, 2>>> shapes{{{0, 0}, {4, 0}, {1, 3}},
                                                             {{0, 0}, {4, 1}, {3, 3}, {0, 2}},
                                                             {{0, 0}, {5, 0}, {6, 3}, {1, 4}},
                                                             {{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}}};
  check_reaching({"valid", "invalid"}, [&](Reached& reached) {
    const auto& shape = *rc::gen::elementOf(shapes);
    std::vector<RationalPoint> vertices;
    for (const auto& v : shape) vertices.push_back({Rational(v[0]), Rational(v[1])});
    const Problem p(Polygon(vertices), FingerRadius::absolute(ratio(1, test::uniform(6, 30))));
    const int n = static_cast<int>(shape.size());
    auto outward = [&](int edge) {
      const RationalPoint& a = vertices[static_cast<std::size_t>(edge)];
      const RationalPoint& b = vertices[static_cast<std::size_t>((edge + 1) % n)];
      return RationalPoint{b.y - a.y, a.x - b.x};
    };
    Grasp from, to;
    std::array<int, 4> edge{};
    for (int i = 0; i < 4; ++i) {
      edge[i] = n == 3 ? std::min(i, 2) : i % n;
      from[i] = FingerPosition::on_edge(p.polygon, edge[i], ratio(test::uniform(1, 16), 16), "from");
    }
    // From a valid grasp (most random ones are not; a regrasp from them says little).
    static const exact::ExactBackend backend;
    RC_PRE(backend.checker(p)->check_grasp(from).verdict == Verdict::valid);
    to = from;
    const int moves = test::uniform(1, 3);
    for (int m = 0; m < moves; ++m) {
      const int k = test::uniform(0, 4);
      const bool forward = *rc::gen::arbitrary<bool>();
      const int target = forward ? (edge[k] + 1) % n : (edge[k] + n - 1) % n;
      if (test::uniform(0, 8) == 0) {
        const int v = forward ? target : edge[k];  // the corner between the two edges
        const RationalPoint d0 = outward((v + n - 1) % n), d1 = outward(v);
        to[k] = FingerPosition::at_vertex(p.polygon, v, d0.x + d1.x, d0.y + d1.y, "to");
      } else {
        // Short of the first finger it meets there, mostly (else it passes it: invalid).
        Rational limit = forward ? Rational(1) : Rational(0);
        for (int j = 0; j < 4; ++j)
          if (j != k && to[j].kind() == FingerPosition::Kind::edge && static_cast<int>(to[j].index()) == target)
            limit = forward ? std::min(limit, to[j].lambda()) : std::max(limit, to[j].lambda());
        const Rational u = ratio(test::uniform(0, 17), 16);
        to[k] = FingerPosition::on_edge(p.polygon, target,
                                        forward ? Rational(u * limit) : Rational(limit + u * (1 - limit)), "to");
      }
    }
    const test::ProblemCase c{p.polygon.exact_vertices(), p.radius_spec, "corners"};
    const nlohmann::json q =
        regrasp_query(c, from, to, Method::sequential, std::nullopt, MappingRule::given, Interpolation::shortest);
    const nlohmann::json a = exact_oracle_answer(q);
    RC_ASSERT(!a.contains("error"));
    RC_ASSERT(a["verdict"] != "degenerate");
    reached("valid", a["verdict"] == "valid");
    reached("invalid", a["verdict"] == "invalid");
    assert_rechecks(q, a);
    const auto valid = a["valid_orders"].get<std::vector<Order>>();
    const Order order = *rc::gen::elementOf(all_permutations());
    nlohmann::json one = q;
    one["order"] = order;
    const nlohmann::json single = exact_oracle_answer(one);
    assert_rechecks(one, single);
    RC_ASSERT((single["verdict"] == "valid") == (std::find(valid.begin(), valid.end(), order) != valid.end()));
    // Backwards: the same paths, each stage run the other way.
    if (a_route_ties(p, from, to)) return;  // the two ways round are different paths
    nlohmann::json reversed =
        regrasp_query(c, to, from, Method::sequential, Order{order[3], order[2], order[1], order[0]},
                      MappingRule::given, Interpolation::shortest);
    RC_ASSERT(exact_oracle_answer(reversed)["verdict"] == single["verdict"]);
  });
}

// 4c. Parallel regrasps between exact contacts in which a finger passes a vertex while others
// move (docs/model.md §6): the cofactors on a piece are cubics, the turning finger's
// separations from the other movers algebraic (proofs/contact_routes.md, claim 5). Two or three
// fingers move, one of them round a corner; every answer re-checks along the re-checker's own
// routes, is never degenerate here, and the regrasp run backwards has the same verdict (the
// same path, unless a route is a half-turn tie).
TEST(BackendProperties, ParallelRegraspsAcrossVerticesWhileOthersMoveAreDecidedAndRecheck) {
  const std::vector<std::vector<std::array<long, 2>>> shapes{{{0, 0}, {4, 1}, {3, 3}, {0, 2}},
                                                             {{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}},
                                                             {{0, 0}, {3, 0}, {5, 2}, {4, 4}, {1, 5}, {-1, 2}}};
  check_reaching({"valid", "invalid", "by a sign change"}, [&](Reached& reached) {
    const auto& shape = *rc::gen::elementOf(shapes);
    std::vector<RationalPoint> vertices;
    for (const auto& v : shape) vertices.push_back({Rational(v[0]), Rational(v[1])});
    const Problem p(Polygon(vertices), FingerRadius::absolute(ratio(1, test::uniform(6, 30))));
    const int n = static_cast<int>(shape.size());
    // Four fingers on four of the edges, in order round the polygon.
    std::array<int, 4> edge{};
    const int skip = test::uniform(0, n);
    for (int i = 0, e = 0; i < 4; ++i, ++e) {
      if (n > 4 && e == skip) ++e;
      edge[i] = e % n;
    }
    // Between valid grasps (a regrasp from or to an invalid one fails at an end, which says
    // little): each drawn until valid, a few times at most.
    static const exact::ExactBackend backend;
    const auto checker = backend.checker(p);
    // Finger k round a corner, from near it (most longer ways lose form closure) to short of
    // the finger on the edge it reaches (else it passes it); one or two others along their own
    // edges.
    const int k = test::uniform(0, 4);
    const bool forward = *rc::gen::arbitrary<bool>();
    const int target = forward ? (edge[k] + 1) % n : (edge[k] + n - 1) % n;
    Grasp from, to;
    bool found = false;
    for (int attempt = 0; attempt < 20 && !found; ++attempt) {
      for (int i = 0; i < 4; ++i)
        from[i] = FingerPosition::on_edge(p.polygon, edge[i], ratio(test::uniform(1, 16), 16), "from");
      const Rational near = ratio(test::uniform(1, 5), 16);
      from[k] = FingerPosition::on_edge(p.polygon, edge[k], forward ? Rational(1 - near) : near, "from");
      found = checker->check_grasp(from).verdict == Verdict::valid;
    }
    RC_PRE(found);
    Rational limit = forward ? Rational(1) : Rational(0);
    for (int j = 0; j < 4; ++j)
      if (j != k && edge[j] == target)
        limit = forward ? std::min(limit, from[j].lambda()) : std::max(limit, from[j].lambda());
    found = false;
    for (int attempt = 0; attempt < 20 && !found; ++attempt) {
      to = from;
      const Rational u = ratio(test::uniform(1, 8), 16);
      to[k] = FingerPosition::on_edge(p.polygon, target,
                                      forward ? Rational(u * limit) : Rational(limit + u * (1 - limit)), "to");
      const int others = test::uniform(1, 3);
      for (int m = 0; m < others; ++m) {
        const int j = (k + 1 + test::uniform(0, 3)) % 4;
        to[j] = FingerPosition::on_edge(p.polygon, edge[j], ratio(test::uniform(1, 16), 16), "to");
      }
      // Now and then the finger on the edge reached crowds towards the corner meanwhile.
      const int crowding = forward ? (k + 1) % 4 : (k + 3) % 4;
      if (edge[crowding] == target && test::uniform(0, 3) == 0)
        to[crowding] = FingerPosition::on_edge(
            p.polygon, target, forward ? ratio(test::uniform(1, 4), 16) : ratio(test::uniform(13, 16), 16), "to");
      found = checker->check_grasp(to).verdict == Verdict::valid;
    }
    RC_PRE(found);
    const test::ProblemCase c{p.polygon.exact_vertices(), p.radius_spec, "corners"};
    const nlohmann::json q =
        regrasp_query(c, from, to, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    const nlohmann::json a = exact_oracle_answer(q);
    RC_ASSERT(!a.contains("error"));
    RC_ASSERT(a["verdict"] != "degenerate");
    reached("valid", a["verdict"] == "valid");
    reached("invalid", a["verdict"] == "invalid");
    reached("by a sign change", a.contains("witness") && a["witness"].contains("sign_change"));
    reached("fingers too close", a.contains("witness") && a["witness"]["reason"] == "finger_overlap");
    assert_rechecks(q, a);
    // Exact valid ⇒ sampled valid (proofs/exact_valid_implies_sampled_valid.md).
    if (a["verdict"] == "valid") {
      static const sampled::SampledBackend sampled(0.95);
      const nlohmann::json answer = Oracle(sampled).answer(q);
      if (answer["verdict"] != "valid") RC_FAIL("sampled not valid\nquery " + q.dump() + "\nanswer " + answer.dump());
    }
    if (a_route_ties(p, from, to)) return;  // the two ways round are different paths
    const nlohmann::json reversed =
        regrasp_query(c, to, from, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    RC_ASSERT(exact_oracle_answer(reversed)["verdict"] == a["verdict"]);
  });
}

// Answers on random simple polygons (random_simple_polygon, d/25 and d/75) re-check on the
// re-checker's own finger locus (tests/recheck/finger_locus.cpp): grasps by parameters, and
// regrasps between valid grasps, parallel or sequential (one order or all), their fingers passing
// notches as they come; a certificate's parts across a notch by every choice of side. Cases the
// re-checker's enclosures cannot settle (a cut of Γ it cannot order, say) are counted, not failed.
TEST(BackendProperties, ParameterAnswersOnSimplePolygonsRecheck) {
  check_reaching({"exact valid", "exact invalid", "valid across a notch"}, [&](Reached& reached) {
    Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
    const test::ProblemCase c{random_simple_polygon(rng), FingerRadius::relative(Rational(*rc::gen::element(25, 75))),
                              "simple"};
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    const Grasp g = *test::grasps();
    const nlohmann::json grasp{{"polygon", vertices_to_json(c.vertices)},
                               {"radius", {{"factor", to_string(c.radius.value())}}},
                               {"query", "grasp"},
                               {"grasp", grasp_to_json(g)}};
    auto rechecks = [&](const nlohmann::json& q, const nlohmann::json& a) {
      const std::string why = recheck::check_answer(recheck::read_query(q), a, 128);
      RC_CLASSIFY(why.rfind("cannot re-check", 0) == 0, "not settled by the re-checker");
      if (!why.empty() && why.rfind("cannot re-check", 0) != 0)
        RC_FAIL(why + "\nquery " + q.dump() + "\nanswer " + a.dump());
      return why.empty();
    };
    rechecks(grasp, exact_oracle_answer(grasp));
    const Grasp a = test::valid_grasp(exact), b = test::partner_grasp(exact, a);
    const Method method = *rc::gen::element(Method::parallel, Method::sequential);
    const std::optional<Order> order = method == Method::sequential && *rc::gen::arbitrary<bool>()
                                           ? std::optional<Order>(*rc::gen::elementOf(all_permutations()))
                                           : std::nullopt;
    const nlohmann::json q = regrasp_query(c, a, b, method, order, MappingRule::given, Interpolation::shortest);
    const nlohmann::json answer = exact_oracle_answer(q);
    RC_ASSERT(!answer.contains("error"));
    if (!rechecks(q, answer)) return;
    bool across = false;
    if (answer.contains("certificate"))
      for (const auto& part : answer["certificate"]["stages"]) across = across || part.value("across_notch", false);
    reached("exact valid", answer["verdict"] == "valid");
    reached("exact invalid", answer["verdict"] == "invalid");
    reached("valid across a notch", across);
  });
}

}  // namespace
}  // namespace regrasp

// The feedthrough graph: execution order, algebraic loops, and what breaks them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/error.h"
#include "framework/model/feedthrough_graph.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"

namespace blocksim {
namespace graph_test {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::UnorderedElementsAre;

// A diagram whose blocks are added against the data flow (consumers first), with a
// fan-out, a two-input block, a Mux and a feedback path closed through an Integrator:
//   c -> s.in1;  s -> g1 -> g2 -> f.in1;  c -> g3 -> f.in2;  f -> m.in1;  g1 -> m.in2
//   f -> integ -> s.in2;  m -> term
Diagram scrambled() {
  Diagram d("scrambled");
  d.add("Terminator", "term");
  d.add("Mux", "m", {{"inputs", "2"}});
  d.add("Integrator", "integ");
  d.add("Fcn", "f", {{"expr", "in1 - in2"}, {"inputs", "2"}});
  d.add("Gain", "g2", {{"K", "2"}});
  d.add("Gain", "g3", {{"K", "3"}});
  d.add("Gain", "g1", {{"K", "-1"}});
  d.add("Sum", "s", {{"signs", "+-"}});
  d.add("Constant", "c", {{"value", "1"}});
  d.connect("c", "s.in1");
  d.connect("integ", "s.in2");
  d.connect("s", "g1");
  d.connect("g1", "g2");
  d.connect("g2", "f.in1");
  d.connect("c", "g3");
  d.connect("g3", "f.in2");
  d.connect("f", "m.in1");
  d.connect("g1", "m.in2");
  d.connect("f", "integ");
  d.connect("m", "term");
  return d;
}

TEST(FeedthroughGraph, TopologicalOrderRespectsEverySuccessorEdge) {
  Diagram d = scrambled();
  FeedthroughGraph g(d);
  ASSERT_TRUE(g.loops().empty());
  std::vector<int> order = g.topological_order();
  ASSERT_EQ(static_cast<int>(order.size()), g.num_outputs());
  std::vector<int> position(order.size());
  for (size_t i = 0; i < order.size(); ++i) position[order[i]] = static_cast<int>(i);
  int edges = 0;
  for (int a = 0; a < g.num_outputs(); ++a)
    for (int b : g.successors()[a]) {
      ++edges;
      EXPECT_LT(position[a], position[b]) << d.output_name(g.output_port(a)) << " -> "
                                          << d.output_name(g.output_port(b));
    }
  // c->s, integ->s, s->g1, g1->g2, g2->f, c->g3, g3->f, f->m, g1->m: the Integrator's
  // output depends on no input, so f -> integ is no edge.
  EXPECT_EQ(edges, 9);
}

TEST(FeedthroughGraph, IntegratorOutputHasNoIncomingEdge) {
  Diagram d = scrambled();
  FeedthroughGraph g(d);
  int integ = g.global_output({d.find_block("integ"), 0});
  for (int a = 0; a < g.num_outputs(); ++a)
    for (int b : g.successors()[a]) EXPECT_NE(b, integ) << d.output_name(g.output_port(a));
}

TEST(ExecutionOrder, EveryFeedthroughConnectionRunsSourceFirst) {
  Diagram d = scrambled();
  // Keep what compile() needs to judge the order; the diagram moves into the model.
  struct Edge {
    std::string from, to;
    bool feeds_through;
  };
  std::vector<Edge> edges;
  for (const auto& c : d.connections()) {
    const Block& to = *d.blocks()[c.to.block].block;
    bool ft = false;
    for (size_t o = 0; o < to.outputs_decl().size(); ++o) ft |= to.feeds_through(static_cast<int>(o), c.to.port);
    edges.push_back({d.blocks()[c.from.block].path, d.blocks()[c.to.block].path, ft});
  }
  auto model = compile(std::move(d));
  const auto& order = model->execution_order();
  std::map<std::string, int> position;
  for (size_t i = 0; i < order.size(); ++i) {
    EXPECT_FALSE(position.count(order[i])) << order[i] << " evaluated twice";
    position[order[i]] = static_cast<int>(i);
  }
  // Every block with an output is evaluated; the Terminator has none.
  EXPECT_EQ(order.size(), 8u);
  EXPECT_FALSE(position.count("term"));
  int checked = 0;
  for (const auto& e : edges) {
    if (!e.feeds_through || !position.count(e.to)) continue;
    ++checked;
    EXPECT_LT(position.at(e.from), position.at(e.to)) << e.from << " -> " << e.to;
  }
  EXPECT_EQ(checked, 9);  // all but f -> integ and m -> term
}

TEST(ExecutionOrder, ValuesFollowTheOrderInOnePass) {
  // If any block ran before its inputs were computed, one outputs pass would read
  // stale zeros. At t0 with integ = 0: s = 1, g1 = -1, g2 = -2, g3 = 3, f = -5.
  auto model = compile(scrambled());
  std::vector<double> x = model->initial_states(0.0);
  ASSERT_TRUE(model->compute_outputs(0.0, x.data()));
  const Diagram& d = model->diagram();
  auto value = [&](const std::string& spec) { return *model->signal(d.output(spec)); };
  EXPECT_DOUBLE_EQ(value("s"), 1.0);
  EXPECT_DOUBLE_EQ(value("g1"), -1.0);
  EXPECT_DOUBLE_EQ(value("g2"), -2.0);
  EXPECT_DOUBLE_EQ(value("g3"), 3.0);
  EXPECT_DOUBLE_EQ(value("f"), -5.0);
  EXPECT_DOUBLE_EQ(model->signal(d.output("m"))[0], -5.0);
  EXPECT_DOUBLE_EQ(model->signal(d.output("m"))[1], -1.0);
}

// c -> s.in1, s -> g1 -> g2 -> s.in2: every block feeds through.
Diagram three_block_loop(const std::string& closing_type = "Gain",
                         std::map<std::string, std::string> closing_params = {{"K", "0.5"}}) {
  Diagram d("loop");
  d.add("Constant", "c", {}, {"loop.xml", 2});
  d.add("Sum", "s", {{"signs", "+-"}}, {"loop.xml", 3});
  d.add("Gain", "g1", {{"K", "2"}}, {"loop.xml", 4});
  d.add(closing_type, "g2", closing_params, {"loop.xml", 5});
  d.connect("c", "s.in1");
  d.connect("s", "g1");
  d.connect("g1", "g2");
  d.connect("g2", "s.in2");
  d.log("g1", "y");
  return d;
}

TEST(AlgebraicLoop, ThreeBlockLoopIsReportedWithAllThreePorts) {
  auto loops = find_algebraic_loops(three_block_loop());
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_THAT(loops[0].ports, UnorderedElementsAre("s.y", "g1.y", "g2.y"));
}

TEST(AlgebraicLoop, CompileTearsItAtOnePortOfTheThree) {
  auto model = compile(three_block_loop());
  ASSERT_EQ(model->algebraic_loops().size(), 1u);
  const AlgebraicLoop& loop = model->algebraic_loops()[0];
  EXPECT_THAT(loop.ports, UnorderedElementsAre("s.y", "g1.y", "g2.y"));
  ASSERT_EQ(loop.tearing.size(), 1u);
  EXPECT_THAT(loop.tearing[0], ::testing::AnyOf("s.y", "g1.y", "g2.y"));
  EXPECT_EQ(loop.unknowns, 1);
  EXPECT_EQ(loop.where.file, "loop.xml");
  EXPECT_EQ(model->num_algebraic(), 1);
  // find_algebraic_loops (used before compiling) reports the same loop and tearing.
  auto found = find_algebraic_loops(three_block_loop());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].tearing, loop.tearing);
  // Every block is evaluated once: cut at the torn port, the loop is a chain.
  EXPECT_EQ(model->execution_order().size(), 4u);
  // With the unknown at its solution (s = 1 - 2*0.5*s: s = 0.5, g1 = 1, g2 = 0.5), one
  // pass computes every signal of the loop.
  const std::map<std::string, double> solution{{"s.y", 0.5}, {"g1.y", 1.0}, {"g2.y", 0.5}};
  double z = solution.at(loop.tearing[0]);
  model->set_algebraic(&z);
  ASSERT_TRUE(model->compute_outputs(0.0, nullptr));
  for (const auto& [port, value] : solution) EXPECT_DOUBLE_EQ(*model->signal(model->diagram().output(port)), value);
}

TEST(AlgebraicLoop, CvodeOnALoopIsAnErrorNamingAllThreePorts) {
  auto model = compile(three_block_loop());
  SimulationOptions o;
  o.t_end = 1;
  o.solver.method = SolverMethod::CvodeBdf;
  try {
    simulate(*model, o);
    FAIL() << "cvode accepted an algebraic loop";
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_THAT(what, MatchesRegex("loop\\.xml:[345]: error: algebraic loop through .*"));
    EXPECT_THAT(what, HasSubstr("s.y"));
    EXPECT_THAT(what, HasSubstr("g1.y"));
    EXPECT_THAT(what, HasSubstr("g2.y"));
    EXPECT_THAT(what, HasSubstr("use ida"));
    EXPECT_THAT(what, HasSubstr("Integrator"));  // says how to break it
    EXPECT_THAT(what, ::testing::Not(HasSubstr("c.y")));
  }
}

TEST(AlgebraicLoop, LoopBrokenByAnIntegratorIsNoLoop) {
  Diagram d = three_block_loop("Integrator", {});
  EXPECT_TRUE(find_algebraic_loops(d).empty());
  auto model = compile(std::move(d));
  // The Integrator's output needs no input, so it can run first; s then g1 follow.
  const auto& order = model->execution_order();
  auto pos = [&](const std::string& n) { return std::find(order.begin(), order.end(), n) - order.begin(); };
  EXPECT_LT(pos("g2"), pos("s"));
  EXPECT_LT(pos("s"), pos("g1"));
  EXPECT_EQ(model->num_states(), 1);
}

TEST(AlgebraicLoop, ProperTransferFunctionBreaksItBiproperDoesNot) {
  EXPECT_TRUE(find_algebraic_loops(three_block_loop("TransferFunction", {{"num", "1"}, {"den", "1, 1"}})).empty());
  auto loops = find_algebraic_loops(three_block_loop("TransferFunction", {{"num", "1, 0"}, {"den", "1, 1"}}));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_THAT(loops[0].ports, UnorderedElementsAre("s.y", "g1.y", "g2.y"));
}

TEST(AlgebraicLoop, SelfLoopIsALoop) {
  Diagram d;
  d.add("Sum", "s", {{"signs", "++"}});
  d.add("Constant", "c");
  d.connect("c", "s.in1");
  d.connect("s", "s.in2");
  auto loops = find_algebraic_loops(d);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_THAT(loops[0].ports, ElementsAre("s.y"));
  EXPECT_THAT(loops[0].tearing, ElementsAre("s.y"));
  EXPECT_EQ(compile(std::move(d))->num_algebraic(), 1);
}

TEST(AlgebraicLoop, TwoSeparateLoopsAreTwoComponents) {
  Diagram d;
  for (const char* p : {"a", "b"}) {
    std::string s = std::string(p) + "s", g = std::string(p) + "g";
    d.add("Constant", std::string(p) + "c");
    d.add("Sum", s, {{"signs", "+-"}});
    d.add("Gain", g);
    d.connect(std::string(p) + "c", s + ".in1");
    d.connect(s, g);
    d.connect(g, s + ".in2");
  }
  auto loops = find_algebraic_loops(d);
  ASSERT_EQ(loops.size(), 2u);
  std::vector<std::vector<std::string>> ports{loops[0].ports, loops[1].ports};
  for (auto& p : ports) std::sort(p.begin(), p.end());
  std::sort(ports.begin(), ports.end());
  EXPECT_THAT(ports[0], ElementsAre("ag.y", "as.y"));
  EXPECT_THAT(ports[1], ElementsAre("bg.y", "bs.y"));
}

TEST(AlgebraicLoop, XmlLoopErrorOfAnExplicitOdeSolverPointsAtALineOfTheLoop) {
  const std::string xml = R"(<diagram name="loop">
  <block type="Constant" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Gain" name="g1" K="2"/>
  <block type="Gain" name="g2" K="0.5"/>
  <connect from="c" to="s.in1"/>
  <connect from="s" to="g1"/>
  <connect from="g1" to="g2"/>
  <connect from="g2" to="s.in2"/>
</diagram>)";
  LoadedDiagram loaded = load_diagram_text(xml, "loop.xml");
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o;
  o.solver.method = SolverMethod::Rk4;
  try {
    simulate(*model, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), MatchesRegex("loop\\.xml:[345]: error: algebraic loop through "
                                       "(s|g1|g2)\\.y, (s|g1|g2)\\.y, (s|g1|g2)\\.y .*"));
  }
}

}  // namespace
}  // namespace blocksim

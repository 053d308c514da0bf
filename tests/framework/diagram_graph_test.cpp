// The diagram as plain data (framework/io/diagram_graph.h) and what the loader keeps
// for it (framework/model/diagram_outline.h): blocks with their ports, wires with
// signal names, subsystems as frames or collapsed, loops and torn signals, x/y
// positions; and where each parameter was set.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "framework/error.h"
#include "framework/io/diagram_graph.h"
#include "framework/loader/xml_loader.h"
#include "framework/loader/recipe.h"
#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace diagram_graph_test {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// y = K (u - y) inside a subsystem (an algebraic loop through fb/e and fb/k); x' = y - x.
const std::string kLoopDiagram = R"(<diagram name="sub_loop">
  <define name="FeedbackGain">
    <parameters><param name="K" value="1" unit="-"/></parameters>
    <inport name="u"/>
    <block type="Sum" name="e" signs="+-" x="10" y="20"/>
    <block type="Gain" name="k" K="K"/>
    <connect from="u" to="e.in1"/>
    <connect from="e" to="k"/>
    <connect from="k" to="e.in2"/>
    <outport name="y" from="k"/>
  </define>
  <parameters><param name="t_step" value="0.5" unit="s"/></parameters>
  <block type="Step" name="r" time="t_step" final="1" x="-5.5" y="3"/>
  <subsystem type="FeedbackGain" name="fb" K="4" x="100" y="0"/>
  <block type="Sum" name="d" signs="+-"/>
  <block type="Integrator" name="x"/>
  <connect from="r" to="fb.u"/>
  <connect from="fb.y" to="d.in1"/>
  <connect from="x" to="d.in2"/>
  <connect from="d" to="x"/>
  <log signal="fb.y" as="y"/>
  <log signal="x" as="x"/>
</diagram>)";

DiagramGraph graph_of(const std::string& xml, int depth = -1) {
  LoadedDiagram loaded = load_diagram_text(xml, "g.xml");
  return describe_diagram(loaded.diagram, loaded.outline, find_algebraic_loops(loaded.diagram), depth);
}

const GraphNode& node(const DiagramGraph& g, const std::string& id) {
  auto it = std::find_if(g.nodes.begin(), g.nodes.end(), [&](const GraphNode& n) { return n.id == id; });
  if (it == g.nodes.end()) throw std::out_of_range(id);
  return *it;
}

std::vector<std::string> names(const std::vector<GraphPort>& ports) {
  std::vector<std::string> out;
  for (const auto& p : ports) out.push_back(p.name);
  return out;
}

std::string wire_text(const GraphWire& w) {
  return w.from_node + "." + w.from_port + "->" + w.to_node + "." + w.to_port + " [" + w.signal + "]";
}

std::vector<std::string> wire_texts(const DiagramGraph& g) {
  std::vector<std::string> out;
  for (const auto& w : g.wires) out.push_back(wire_text(w));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(DiagramGraph, BlocksPortsWiresAndFramesOfTheExpandedDiagram) {
  const DiagramGraph g = graph_of(kLoopDiagram);
  EXPECT_EQ(g.name, "sub_loop");
  ASSERT_EQ(g.nodes.size(), 5u);
  EXPECT_THAT(names(node(g, "fb/e").inputs), ElementsAre("in1", "in2"));
  EXPECT_THAT(names(node(g, "fb/e").outputs), ElementsAre("y"));
  EXPECT_EQ(node(g, "fb/e").parent, "fb");
  EXPECT_EQ(node(g, "fb/e").type, "Sum");
  EXPECT_EQ(node(g, "r").parent, "");
  ASSERT_EQ(g.frames.size(), 1u);
  EXPECT_EQ(g.frames[0].id, "fb");
  EXPECT_EQ(g.frames[0].type, "FeedbackGain");
  // Every flat connection, named by the logged column where there is one ("y" for
  // fb/k.y), else by the driving block and port.
  EXPECT_THAT(wire_texts(g), ElementsAre("d.y->x.u [d.y]", "fb/e.y->fb/k.u [e.y]", "fb/k.y->d.in1 [y]",
                                         "fb/k.y->fb/e.in2 [y]", "r.y->fb/e.in1 [r.y]", "x.y->d.in2 [x]"));
}

TEST(DiagramGraph, TheLoopAndItsTornSignalAreTheCompilersOwn) {
  LoadedDiagram loaded = load_diagram_text(kLoopDiagram, "g.xml");
  const auto loops = find_algebraic_loops(loaded.diagram);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].tearing.size(), 1u);
  const DiagramGraph g = describe_diagram(loaded.diagram, loaded.outline, loops);
  ASSERT_EQ(g.loops.size(), 1u);
  EXPECT_EQ(g.loops[0].torn, loops[0].tearing);
  const std::string torn = loops[0].tearing[0];  // "fb/e.y" or "fb/k.y"
  for (const auto& w : g.wires) {
    EXPECT_EQ(w.torn, w.from_node + "." + w.from_port == torn) << wire_text(w);
    // Only the two wires between e and k close the loop; k -> d leaves it.
    const bool inside = (w.from_node == "fb/e" && w.to_node == "fb/k") || (w.from_node == "fb/k" && w.to_node == "fb/e");
    EXPECT_EQ(w.in_loop, inside) << wire_text(w);
  }
  EXPECT_TRUE(node(g, "fb/e").in_loop);
  EXPECT_FALSE(node(g, "d").in_loop);
}

TEST(DiagramGraph, DepthZeroCollapsesTheSubsystemOntoItsPorts) {
  const DiagramGraph g = graph_of(kLoopDiagram, 0);
  EXPECT_TRUE(g.frames.empty());
  ASSERT_EQ(g.nodes.size(), 4u);
  const GraphNode& fb = node(g, "fb");
  EXPECT_TRUE(fb.is_subsystem);
  EXPECT_EQ(fb.type, "FeedbackGain");
  EXPECT_THAT(names(fb.inputs), ElementsAre("u"));
  EXPECT_THAT(names(fb.outputs), ElementsAre("y"));
  EXPECT_TRUE(fb.in_loop);  // the loop is inside it
  EXPECT_THAT(wire_texts(g), ElementsAre("d.y->x.u [d.y]", "fb.y->d.in1 [y]", "r.y->fb.u [r.y]", "x.y->d.in2 [x]"));
  // Depth 1 draws the top-level subsystem as a frame again.
  EXPECT_EQ(graph_of(kLoopDiagram, 1).frames.size(), 1u);
}

TEST(DiagramGraph, PositionsFromTheFileAreKeptOthersAbsent) {
  const DiagramGraph g = graph_of(kLoopDiagram);
  ASSERT_TRUE(node(g, "r").position);
  EXPECT_EQ(*node(g, "r").position, (LayoutPosition{-5.5, 3}));
  ASSERT_TRUE(node(g, "fb/e").position);
  EXPECT_EQ(*node(g, "fb/e").position, (LayoutPosition{10, 20}));
  EXPECT_FALSE(node(g, "d").position);
  ASSERT_TRUE(g.frames[0].position);
  EXPECT_EQ(*g.frames[0].position, (LayoutPosition{100, 0}));
  EXPECT_EQ(*node(graph_of(kLoopDiagram, 0), "fb").position, (LayoutPosition{100, 0}));
}

TEST(DiagramGraph, JsonCarriesTheSameStructure) {
  const DiagramGraph g = graph_of(kLoopDiagram);
  const auto j = nlohmann::json::parse(graph_json(g));
  ASSERT_EQ(j["nodes"].size(), g.nodes.size());
  ASSERT_EQ(j["wires"].size(), g.wires.size());
  for (const auto& n : j["nodes"])
    if (n["id"] == "r") {
      EXPECT_EQ(n["x"], -5.5);
      EXPECT_EQ(n["type"], "Step");
      EXPECT_EQ(n["outputs"][0]["name"], "y");
      EXPECT_EQ(n["line"], 13);
    } else if (n["id"] == "d") {
      EXPECT_FALSE(n.contains("x"));
    }
  EXPECT_EQ(j["frames"][0]["id"], "fb");
  EXPECT_EQ(j["loops"][0]["torn"].size(), 1u);
}

TEST(DiagramOutline, PositionsLeaveParametersAndValuesAlone) {
  // The same diagram without x/y compiles to the same blocks and parameters.
  std::string plain = kLoopDiagram;
  for (const std::string attr : {" x=\"10\" y=\"20\"", " x=\"-5.5\" y=\"3\"", " x=\"100\" y=\"0\""})
    plain.erase(plain.find(attr), attr.size());
  LoadedDiagram with = load_diagram_text(kLoopDiagram, "a.xml"), without = load_diagram_text(plain, "b.xml");
  ASSERT_EQ(with.diagram.blocks().size(), without.diagram.blocks().size());
  EXPECT_TRUE(without.outline.positions.empty());
  EXPECT_EQ(with.outline.positions.size(), 3u);
  for (size_t b = 0; b < with.diagram.blocks().size(); ++b)
    EXPECT_TRUE(same_structure(*with.diagram.blocks()[b].block, *without.diagram.blocks()[b].block));
}

TEST(DiagramOutline, BadPositionsAreInputErrorsAtTheirLine) {
  auto error_of = [](const std::string& xml) {
    try {
      load_diagram_text(xml, "p.xml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of("<diagram>\n<block type=\"Constant\" name=\"c\" x=\"left\" y=\"1\"/>\n</diagram>"),
              HasSubstr("p.xml:2: error: 'c': layout position x=\"left\" is not a finite number"));
  EXPECT_THAT(error_of("<diagram>\n<block type=\"Constant\" name=\"c\" x=\"1\"/>\n</diagram>"),
              HasSubstr("p.xml:2: error: 'c': a layout position needs both x and y"));
  EXPECT_THAT(error_of("<diagram>\n<block type=\"Constant\" name=\"c\" x=\"1\" y=\"inf\"/>\n</diagram>"),
              HasSubstr("not a finite number"));
}

TEST(DiagramOutline, ASubsystemParameterNamedXStaysAParameter) {
  const std::string xml = R"(<diagram>
  <define name="Offset">
    <parameters><param name="x" value="1"/></parameters>
    <inport name="u"/>
    <block type="Bias" name="b" bias="x"/>
    <connect from="u" to="b"/>
    <outport name="y" from="b"/>
  </define>
  <block type="Constant" name="c" value="2"/>
  <subsystem type="Offset" name="o" x="5"/>
  <connect from="c" to="o.u"/>
  <log signal="o.y" as="y"/>
</diagram>)";
  LoadedDiagram loaded = load_diagram_text(xml, "o.xml");
  EXPECT_TRUE(loaded.outline.positions.empty());
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o = loaded.simulation;
  o.t_end = 0.01;
  EXPECT_DOUBLE_EQ(simulate(*model, o).column("y").back(), 7.0);
}

TEST(DiagramOutline, ConnectionsRecordTheSubsystemPortsTheyCross) {
  LoadedDiagram loaded = load_diagram_text(kLoopDiagram, "g.xml");
  const auto& d = loaded.diagram;
  ASSERT_EQ(loaded.outline.connection_via.size(), d.connections().size());
  for (size_t k = 0; k < d.connections().size(); ++k) {
    const std::string from = d.output_name(d.connections()[k].from), to = d.input_name(d.connections()[k].to);
    const auto& via = loaded.outline.connection_via[k];
    if (from == "r.y") EXPECT_THAT(via, ElementsAre(PortCrossing{"fb", false, "u"})) << to;
    else if (from == "fb/k.y" && to == "d.in1") EXPECT_THAT(via, ElementsAre(PortCrossing{"fb", true, "y"}));
    else EXPECT_TRUE(via.empty()) << from << " -> " << to;
  }
  ASSERT_EQ(loaded.outline.subsystems.size(), 1u);
  EXPECT_THAT(loaded.outline.subsystems[0].inports, ElementsAre("u"));
  EXPECT_EQ(loaded.outline.subsystems[0].where.line, 14);
}

TEST(ParameterOrigins, DefaultInstanceOverrideAndParameterFile) {
  LoadOptions load;
  load.overrides = {{"t_step", "0.25"}, {"fb/K", "3"}};
  load.overrides_origin = "--set";
  load.override_locations["fb/K"] = {"p.xml", 7};
  LoadedDiagram loaded = load_diagram_text(kLoopDiagram, "g.xml", load);
  ASSERT_EQ(loaded.parameters.size(), 1u);
  EXPECT_EQ(loaded.parameters[0].origin, "--set");
  EXPECT_EQ(loaded.parameters[0].value, 0.25);
  const auto& scopes = loaded.recipe->scopes;
  ASSERT_EQ(scopes.size(), 2u);
  EXPECT_EQ(scopes[1].entries[0].origin, "the parameter file");
  EXPECT_EQ(scopes[1].entries[0].set_at.line, 7);
  LoadedDiagram plain = load_diagram_text(kLoopDiagram, "g.xml");
  EXPECT_EQ(plain.parameters[0].origin, "default");
  EXPECT_EQ(plain.parameters[0].set_at.line, 12);
  EXPECT_EQ(plain.recipe->scopes[1].entries[0].origin, "instance");  // K="4" on the instance
  EXPECT_EQ(plain.recipe->scopes[1].entries[0].set_at.line, 14);
}

}  // namespace
}  // namespace blocksim

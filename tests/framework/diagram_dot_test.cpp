// A DiagramGraph as DOT text (framework/io/diagram_dot.h) and rendered by libgvc
// (framework/io/graphviz_render.h): every block, port, signal name and subsystem
// appears; loops and torn signals are marked; the SVG is XML, the PNG a PNG.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <map>
#include <sstream>

#include "framework/error.h"
#include "framework/io/diagram_dot.h"
#include "framework/io/graphviz_render.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"

namespace blocksim {
namespace diagram_dot_test {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kDiagram = R"(<diagram name="small">
  <define name="Plant">
    <inport name="u"/>
    <block type="Gain" name="k" K="2"/>
    <block type="Integrator" name="i"/>
    <connect from="u" to="k"/>
    <connect from="k" to="i"/>
    <outport name="pos" from="i" unit="m"/>
  </define>
  <block type="Step" name="r" x="0" y="40"/>
  <block type="Sum" name="e" signs="+-"/>
  <subsystem type="Plant" name="plant"/>
  <connect from="r" to="e.in1"/>
  <connect from="e" to="plant.u"/>
  <connect from="plant.pos" to="e.in2"/>
  <log signal="plant.pos" as="position"/>
  <log signal="e" as="error"/>
</diagram>)";

// y = 0.5 (r - y): an algebraic loop through e and g.
const std::string kLoop = R"(<diagram name="loop">
  <block type="Constant" name="r" value="1"/>
  <block type="Sum" name="e" signs="+-"/>
  <block type="Gain" name="g" K="0.5"/>
  <connect from="r" to="e.in1"/>
  <connect from="e" to="g"/>
  <connect from="g" to="e.in2"/>
  <log signal="g" as="y"/>
</diagram>)";

std::string dot_of(const std::string& xml, int depth = -1) {
  LoadedDiagram loaded = load_diagram_text(xml, "d.xml");
  return diagram_dot(describe_diagram(loaded.diagram, loaded.outline, find_algebraic_loops(loaded.diagram), depth));
}

TEST(DiagramDot, HasEveryBlockPortSignalAndCluster) {
  const std::string dot = dot_of(kDiagram);
  EXPECT_THAT(dot, HasSubstr("rankdir=LR"));
  for (const char* id : {"\"r\" [", "\"e\" [", "\"plant/k\" [", "\"plant/i\" ["}) EXPECT_THAT(dot, HasSubstr(id));
  // Port cells: Sum's in1, in2 and y; Gain's u.
  for (const char* port : {"port=\"i0\" bgcolor=\"#f4f4f4\">in1<", "port=\"i1\" bgcolor=\"#f4f4f4\">in2<",
                           "port=\"o0\" bgcolor=\"#f4f4f4\">y<"})
    EXPECT_THAT(dot, HasSubstr(port));
  EXPECT_THAT(dot, HasSubstr("subgraph \"cluster_plant\""));
  EXPECT_THAT(dot, HasSubstr("<b>plant</b> : Plant"));
  // Wires from port to port, labelled with the logged names.
  EXPECT_THAT(dot, HasSubstr("\"plant/i\":o0:e -> \"e\":i1:w [label=\"position\"]"));
  EXPECT_THAT(dot, HasSubstr("\"e\":o0:e -> \"plant/k\":i0:w [label=\"error\"]"));
  EXPECT_THAT(dot, HasSubstr("\"r\":o0:e -> \"e\":i0:w [label=\"r.y\"]"));  // not logged
  EXPECT_THAT(dot, HasSubstr("pos=\"0,-40!\""));
  EXPECT_THAT(dot, Not(HasSubstr("<font point-size=\"7\"></font>")));  // no unit, no font
  EXPECT_THAT(dot, Not(HasSubstr("(torn)")));
}

TEST(DiagramDot, CollapsedSubsystemIsOneNodeWithItsPorts) {
  const std::string dot = dot_of(kDiagram, 0);
  EXPECT_THAT(dot, Not(HasSubstr("cluster_")));
  EXPECT_THAT(dot, Not(HasSubstr("plant/k")));
  EXPECT_THAT(dot, HasSubstr("\"plant\" [label=<<table border=\"3\""));
  EXPECT_THAT(dot, HasSubstr("\"plant\":o0:e -> \"e\":i1:w [label=\"position\"]"));
  // The outport's declared unit in small print beside it; the inport declares none.
  EXPECT_THAT(dot, HasSubstr(">pos<font point-size=\"7\"> [m]</font></td>"));
  EXPECT_THAT(dot, HasSubstr("bgcolor=\"#f4f4f4\">u</td>"));
}

TEST(DiagramDot, TornSignalAndLoopAreMarked) {
  LoadedDiagram loaded = load_diagram_text(kLoop, "l.xml");
  const auto loops = find_algebraic_loops(loaded.diagram);
  ASSERT_EQ(loops.size(), 1u);
  const std::string torn = loops[0].tearing.at(0);  // "e.y" or "g.y"
  const std::string dot = diagram_dot(describe_diagram(loaded.diagram, loaded.outline, loops));
  // g.y is logged as y; e.y is not.
  const std::string torn_wire = torn == "e.y" ? "\"e\":o0:e -> \"g\":i0:w [label=\"e.y (torn)\", color=\"#cc0000\""
                                              : "\"g\":o0:e -> \"e\":i1:w [label=\"y (torn)\", color=\"#cc0000\"";
  EXPECT_THAT(dot, HasSubstr(torn_wire));
  const std::string loop_wire = torn == "e.y" ? "\"g\":o0:e -> \"e\":i1:w [label=\"y\", color=\"#d55e00\", style=bold"
                                              : "\"e\":o0:e -> \"g\":i0:w [label=\"e.y\", color=\"#d55e00\", style=bold";
  EXPECT_THAT(dot, HasSubstr(loop_wire));
  EXPECT_THAT(dot, HasSubstr("\"r\":o0:e -> \"e\":i0:w [label=\"r.y\"]"));  // outside the loop
}

TEST(GraphvizRender, SvgIsXmlWithEveryBlock) {
  const std::string svg = render_dot(dot_of(kDiagram), "svg");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  for (const char* text : {">r<", ">e<", ">k<", ">i<", ">position<", ">error<", ">plant<"}) EXPECT_THAT(svg, HasSubstr(text));
}

TEST(GraphvizRender, PngHasThePngSignature) {
  const std::string png = render_dot(dot_of(kDiagram), "png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// Node centres of Graphviz's "plain" output, in inches.
std::map<std::string, std::pair<double, double>> plain_centres(const std::string& plain) {
  std::map<std::string, std::pair<double, double>> centres;
  std::istringstream in(plain);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string kind, name;
    double x = 0, y = 0;
    if (words >> kind >> name >> x >> y && kind == "node") centres[name] = {x, y};
  }
  return centres;
}

TEST(GraphvizRender, PositionsFromTheFileArePinnedWithNeato) {
  std::string xml = kLoop;
  xml.replace(xml.find("name=\"r\""), 8, "name=\"r\" x=\"0\" y=\"0\"");
  xml.replace(xml.find("name=\"g\""), 8, "name=\"g\" x=\"360\" y=\"144\"");
  const auto centres = plain_centres(render_dot(dot_of(xml), "plain", "neato"));
  ASSERT_TRUE(centres.count("r") && centres.count("g"));
  // 360 and 144 points right and down: 5 and 2 inches, Graphviz's y upwards.
  EXPECT_NEAR(centres.at("g").first - centres.at("r").first, 5.0, 1e-3);
  EXPECT_NEAR(centres.at("r").second - centres.at("g").second, 2.0, 1e-3);
}

TEST(GraphvizRender, FailuresAreIoErrorsWithGraphvizsMessage) {
  try {
    render_dot("digraph { a -> ", "svg");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("graphviz: the DOT text does not parse: "));
    EXPECT_THAT(e.what(), HasSubstr("syntax error"));
  }
  EXPECT_THROW(render_dot("digraph { a }", "no-such-format"), IoError);
  EXPECT_THROW(render_dot("digraph { a }", "svg", "no-such-engine"), IoError);
  // A label Graphviz cannot read is an error, not a drawing with the bare node name.
  EXPECT_THROW(render_dot("digraph { a [label=<<table><tr><td><font></font></td></tr></table>>]; }", "svg"), IoError);
  // Graphviz is usable again after a failure.
  EXPECT_THAT(render_dot("digraph { a }", "svg"), HasSubstr("<svg"));
}

}  // namespace
}  // namespace blocksim

// The solver choices' name tables: every name parses to its value and back, an
// unknown name lists the known ones, help texts come from the tables, `auto` is
// resolved in one place, and a diagram's <simulation> reports a bad name at its line.
#include "framework/solvers/solver_choices.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/loader/xml_loader.h"

namespace blocksim {
namespace solver_choices_test {

using ::testing::HasSubstr;

template <typename E>
void expect_round_trip() {
  const std::vector<std::string> names = choice_names<E>();
  ASSERT_EQ(names.size(), choice_table(E{}).entries.size());
  for (const auto& c : choice_table(E{}).entries) {
    EXPECT_EQ(parse_choice<E>(c.name), c.value) << c.name;
    EXPECT_EQ(name_of(c.value), c.name);
  }
}

TEST(SolverChoices, EveryNameParsesToItsValueAndBack) {
  expect_round_trip<SolverMethod>();
  expect_round_trip<LinearSolverKind>();
  expect_round_trip<JacobianKind>();
  EXPECT_EQ(parse_choice<SolverMethod>("cvode-adams"), SolverMethod::CvodeAdams);
  EXPECT_EQ(parse_choice<LinearSolverKind>("klu"), LinearSolverKind::Klu);
  EXPECT_EQ(parse_choice<JacobianKind>("fd"), JacobianKind::Fd);
}

TEST(SolverChoices, AnUnknownNameListsTheKnownOnes) {
  EXPECT_THAT([] { parse_choice<SolverMethod>("euler"); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("unknown solver 'euler' (solvers: auto, cvode-bdf, cvode-adams, ida, rk4)")));
  EXPECT_THAT([] { parse_choice<LinearSolverKind>("lapack"); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("unknown linear solver 'lapack' (linear solvers: auto, dense, band, klu)")));
  EXPECT_THAT([] { parse_choice<JacobianKind>("exact"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("unknown Jacobian 'exact' (Jacobians: auto, analytic, fd)")));
  EXPECT_THROW(parse_choice<SolverMethod>("CVODE-BDF"), InputError);  // names are exact
  EXPECT_THROW(parse_choice<SolverMethod>(""), InputError);
}

TEST(SolverChoices, HelpTextsComeFromTheTables) {
  EXPECT_EQ(choice_help<JacobianKind>(),
            "auto (default: analytic when every block that matters provides partial derivatives, else fd) | "
            "analytic | fd");
  EXPECT_THAT(choice_help<SolverMethod>(), HasSubstr(") | cvode-bdf | cvode-adams | ida | rk4"));
}

TEST(SolverChoices, AutoIsIdaWithAlgebraicLoopsAndCvodeBdfWithout) {
  EXPECT_EQ(resolve_solver_method(SolverMethod::Auto, false), SolverMethod::CvodeBdf);
  EXPECT_EQ(resolve_solver_method(SolverMethod::Auto, true), SolverMethod::Ida);
  for (SolverMethod m : {SolverMethod::CvodeBdf, SolverMethod::CvodeAdams, SolverMethod::Ida, SolverMethod::Rk4}) {
    EXPECT_EQ(resolve_solver_method(m, false), m);
    EXPECT_EQ(resolve_solver_method(m, true), m);  // solver_method_for rejects it for a DAE
  }
}

TEST(SolverChoices, TheSimulationElementNamesTheLineOfABadSolver) {
  const char* xml = R"(<diagram name="d">
  <block type="Constant" name="c" value="1"/>
  <simulation t_end="1"
              solver="euler"/>
</diagram>
)";
  EXPECT_THAT([&] { load_diagram_text(xml, "d.xml"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr(
                  "d.xml:3: error: <simulation> solver: unknown solver 'euler' (solvers: auto, cvode-bdf, cvode-adams, "
                  "ida, rk4)")));
  const char* ok = R"(<diagram name="d"><simulation solver="rk4" jacobian="fd" linear_solver="band"/></diagram>)";
  const SolverOptions s = load_diagram_text(ok, "d.xml").simulation.solver;
  EXPECT_EQ(s.method, SolverMethod::Rk4);
  EXPECT_EQ(s.jacobian, JacobianKind::Fd);
  EXPECT_EQ(s.linear_solver, LinearSolverKind::Band);
}

}  // namespace
}  // namespace blocksim

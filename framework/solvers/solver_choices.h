// The three solver choices a diagram's <simulation> and the command line make: the
// integration method, cvode-bdf's linear solver and its Jacobian. Each is an enum
// with one name table below; the names are parsed once, where they are read (the XML
// loader, the command line), and help texts and error lists come from the tables.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "framework/error.h"
#include "framework/text.h"

namespace blocksim {

enum class SolverMethod { Auto, CvodeBdf, CvodeAdams, Ida, Rk4 };
enum class LinearSolverKind { Auto, Dense, Band, Klu };
enum class JacobianKind { Auto, Analytic, Fd };

// One value of a choice: its name and, where the name does not say it, what it does.
template <typename E>
struct Choice {
  E value;
  std::string_view name;
  std::string_view note = {};
};

// A choice's name table, and what to call it in messages ("unknown solver 'x'
// (solvers: ...)").
template <typename E>
struct ChoiceTable {
  std::string_view what, plural;
  std::span<const Choice<E>> entries;
};

inline constexpr Choice<SolverMethod> kSolverMethods[] = {
    {SolverMethod::Auto, "auto", "default: cvode-bdf, or ida when the diagram has algebraic loops"},
    {SolverMethod::CvodeBdf, "cvode-bdf"},
    {SolverMethod::CvodeAdams, "cvode-adams"},
    {SolverMethod::Ida, "ida"},
    {SolverMethod::Rk4, "rk4"},
};
// `auto` takes KLU from kAutoSparseStates states on (framework/solvers/solver.h).
inline constexpr Choice<LinearSolverKind> kLinearSolvers[] = {
    {LinearSolverKind::Auto, "auto", "default: klu from 20 states if the Jacobian is sparse, else dense"},
    {LinearSolverKind::Dense, "dense"},
    {LinearSolverKind::Band, "band"},
    {LinearSolverKind::Klu, "klu"},
};
inline constexpr Choice<JacobianKind> kJacobians[] = {
    {JacobianKind::Auto, "auto", "default: analytic when every block that matters provides partial derivatives, else fd"},
    {JacobianKind::Analytic, "analytic"},
    {JacobianKind::Fd, "fd"},
};

// The table of each choice; the argument only selects it.
constexpr ChoiceTable<SolverMethod> choice_table(SolverMethod) { return {"solver", "solvers", kSolverMethods}; }
constexpr ChoiceTable<LinearSolverKind> choice_table(LinearSolverKind) {
  return {"linear solver", "linear solvers", kLinearSolvers};
}
constexpr ChoiceTable<JacobianKind> choice_table(JacobianKind) { return {"Jacobian", "Jacobians", kJacobians}; }

template <typename E>
std::string_view name_of(E value) {
  for (const auto& c : choice_table(E{}).entries)
    if (c.value == value) return c.name;
  return "?";
}

// Every name of the choice, in table order: "auto", "cvode-bdf", ...
template <typename E>
std::vector<std::string> choice_names() {
  std::vector<std::string> names;
  for (const auto& c : choice_table(E{}).entries) names.emplace_back(c.name);
  return names;
}

// "auto (default: ...) | cvode-bdf | ...", for help texts.
template <typename E>
std::string choice_help() {
  return join(choice_table(E{}).entries, " | ", [](const Choice<E>& c) {
    return std::string(c.name) + (c.note.empty() ? "" : " (" + std::string(c.note) + ")");
  });
}

// The value named `text`; InputError "unknown solver 'x' (solvers: auto, ...)" otherwise.
template <typename E>
E parse_choice(std::string_view text) {
  for (const auto& c : choice_table(E{}).entries)
    if (c.name == text) return c.value;
  throw InputError("unknown " + std::string(choice_table(E{}).what) + " '" + std::string(text) + "' (" +
                   std::string(choice_table(E{}).plural) + ": " + join(choice_names<E>()) + ")");
}

// The method `auto` stands for: ida for a problem with algebraic loops (a DAE),
// cvode-bdf otherwise. Any other method is returned as it is. The one place `auto`
// is resolved.
SolverMethod resolve_solver_method(SolverMethod requested, bool algebraic_loops);

}  // namespace blocksim

// What `blocksim fit` prints and writes: the report on stdout, the parameter file,
// the JSON result and the plots of data against the fitted model.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "framework/io/output_files.h"
#include "framework/studies/fit.h"

namespace blocksim::cli {

// What the command line asks to fit.
struct FitProblem {
  std::shared_ptr<const DiagramTemplate> main_diagram;
  std::vector<FitExperiment> experiments;
  std::vector<TunedParameter> params;
};

void print_fit_report(std::ostream& out, const FitProblem& p, const FitOptions& o, const FitResult& r, double wall);
void write_fit_parameters(std::ostream& out, const FitProblem& p, const FitOptions& o, const FitResult& r);
void write_fit_json(std::ostream& out, const FitProblem& p, const FitOptions& o, const FitResult& r, double wall);
// For every experiment with data: DIR/LABEL.png, one panel per matched signal with
// the data and the model at the estimate (the CSVs it is drawn from beside it), all
// part of `outputs`. Returns the PNG paths.
std::vector<std::string> write_fit_plots(const std::string& dir, const FitProblem& p, const FitResult& r,
                                         OutputSet& outputs);

}  // namespace blocksim::cli

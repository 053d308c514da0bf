#include "blocks/continuous/zero_pole.h"

#include <cmath>
#include <complex>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void ZeroPole::declare_params(ParamSchema& s) {
  s.vector("zeros", "rad/s", "", "real parts of the zeros (empty: none)")
      .vector("zeros_imag", "rad/s", "", "imaginary parts of the zeros (empty: all real)")
      .vector("poles", "rad/s", "-1", "real parts of the poles", checks::not_empty())
      .vector("poles_imag", "rad/s", "", "imaginary parts of the poles (empty: all real)")
      .scalar("K", "-", "1", "gain");
}

std::vector<double> ZeroPole::expand_roots(const std::vector<double>& re, const std::vector<double>& im,
                                           const std::string& param) {
  if (!im.empty() && im.size() != re.size())
    throw ParamError(param + "_imag", "parameter '" + param + "_imag' has " + std::to_string(im.size()) +
                                          " values for " + std::to_string(re.size()) + " " + param);
  std::vector<std::complex<double>> c{1.0};  // descending powers
  for (size_t k = 0; k < re.size(); ++k) {
    const std::complex<double> r(re[k], im.empty() ? 0.0 : im[k]);
    c.push_back(0.0);
    for (size_t j = c.size() - 1; j > 0; --j) c[j] -= r * c[j - 1];
  }
  std::vector<double> out;
  double scale = 1.0;
  for (const auto& v : c) scale = std::max(scale, std::abs(v));
  for (const auto& v : c) {
    if (std::abs(v.imag()) > 1e-9 * scale)
      throw ParamError(param, "parameter '" + param + "': the complex " + param +
                                  " do not come in conjugate pairs (each a + bi needs a - bi)");
    out.push_back(v.real());
  }
  return out;
}

namespace {

std::vector<double> numerator(const Params& p) {
  if (p.vector("zeros").size() > p.vector("poles").size())
    throw ParamError("zeros", "parameter 'zeros' has " + std::to_string(p.vector("zeros").size()) + " zeros for " +
                                  std::to_string(p.vector("poles").size()) +
                                  " poles: the transfer function is improper; give no more zeros than poles");
  std::vector<double> num = ZeroPole::expand_roots(p.vector("zeros"), p.vector("zeros_imag"), "zeros");
  for (double& v : num) v *= p.scalar("K");
  return num;
}

}  // namespace

ZeroPole::ZeroPole(const Params& p)
    : TransferFunction(numerator(p), expand_roots(p.vector("poles"), p.vector("poles_imag"), "poles")) {}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::ZeroPole, "ZeroPole", "continuous",
                        "y = K prod(s - z)/prod(s - p) u, complex roots in conjugate pairs")

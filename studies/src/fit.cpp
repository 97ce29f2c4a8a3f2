#include <odeval/studies/fit.hpp>

#include <cmath>
#include <limits>
#include <sstream>

namespace odeval {

Real log_log_slope(const std::vector<Real>& x, const std::vector<Real>& y) {
  const auto n = static_cast<Real>(x.size());
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Real lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

namespace {

Real local_order(Real dt_a, Real e_a, Real dt_b, Real e_b) { return std::log(e_a / e_b) / std::log(dt_a / dt_b); }

std::string join(const std::vector<std::size_t>& idx) {
  std::ostringstream out;
  for (std::size_t k = 0; k < idx.size(); ++k) out << (k ? "," : "") << idx[k];
  return out.str();
}

}  // namespace

OrderFit fit_order(const std::vector<Real>& dts, const std::vector<Real>& errors, const std::vector<bool>& valid,
                   const OrderFitRule& rule) {
  OrderFit fit;
  fit.used.assign(dts.size(), false);
  std::vector<std::size_t> kept, diverged, floor, pre, coarse;
  for (std::size_t k = 0; k < dts.size(); ++k) {
    if (!valid[k] || !std::isfinite(errors[k])) {
      diverged.push_back(k);
    } else if (errors[k] < rule.floor) {
      floor.push_back(k);
    } else if (errors[k] > rule.ceiling) {
      pre.push_back(k);
    } else {
      kept.push_back(k);
    }
  }
  // Step 4: kept is ordered coarse to fine.
  while (kept.size() >= 3) {
    const std::size_t a = kept[0], b = kept[1];
    const std::size_t y = kept[kept.size() - 2], z = kept.back();
    const Real coarse = local_order(dts[a], errors[a], dts[b], errors[b]);
    const Real fine = local_order(dts[y], errors[y], dts[z], errors[z]);
    if (std::abs(coarse - fine) <= rule.order_tolerance) break;
    pre.push_back(a);
    kept.erase(kept.begin());
  }
  while (kept.size() > rule.max_points) {
    coarse.push_back(kept.front());
    kept.erase(kept.begin());
  }
  std::ostringstream why;
  auto note = [&](const char* what, const std::vector<std::size_t>& idx) {
    if (idx.empty()) return;
    if (why.tellp() > 0) why << "; ";
    why << what << " " << join(idx);
  };
  note("diverged:", diverged);
  note("at the roundoff floor:", floor);
  note("pre-asymptotic:", pre);
  const std::string finest = "coarser than the " + std::to_string(rule.max_points) + " finest:";
  note(finest.c_str(), coarse);
  fit.why = why.str();
  if (kept.size() < 2) {
    fit.order = std::numeric_limits<Real>::quiet_NaN();
    if (!fit.why.empty()) fit.why += "; ";
    fit.why += "fewer than two points in the asymptotic range";
    return fit;
  }
  std::vector<Real> x, y;
  for (std::size_t k : kept) {
    fit.used[k] = true;
    x.push_back(dts[k]);
    y.push_back(errors[k]);
  }
  fit.ok = true;
  fit.order = log_log_slope(x, y);
  return fit;
}

}  // namespace odeval

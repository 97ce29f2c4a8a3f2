#include <odeval/runs/fit.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace odeval::runs {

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

Real rounding_level(std::int64_t steps, Real magnitude, Real epsilon) {
  return epsilon * std::sqrt(static_cast<Real>(steps)) * magnitude;
}

std::size_t OrderFit::count(LeftOut reason) const {
  return static_cast<std::size_t>(std::count(why_k.begin(), why_k.end(), reason));
}

namespace {

Real local_order(const LadderPoint& a, const LadderPoint& b) {
  return std::log(a.error / b.error) / std::log(a.dt / b.dt);
}

std::string join(const std::vector<std::size_t>& idx) {
  std::ostringstream out;
  for (std::size_t k = 0; k < idx.size(); ++k) out << (k ? "," : "") << idx[k];
  return out.str();
}

}  // namespace

OrderFit fit_order(const std::vector<LadderPoint>& ladder, const OrderFitRule& rule) {
  OrderFit fit;
  const std::size_t n = ladder.size();
  fit.used.assign(n, false);
  fit.why_k.assign(n, LeftOut::kept);
  for (std::size_t k = 0; k < n; ++k) {
    const LadderPoint& pt = ladder[k];
    if (!pt.valid || !std::isfinite(pt.error)) {
      fit.why_k[k] = LeftOut::diverged;
    } else if (pt.rounding) {
      fit.why_k[k] = LeftOut::rounding;
    } else if (pt.error < rule.reference_floor) {
      fit.why_k[k] = LeftOut::reference;
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n; ++k) {
    if (fit.why_k[k] != LeftOut::kept) continue;
    if (ladder[k].error > rule.ceiling) {
      fit.why_k[k] = LeftOut::pre_asymptotic;
    } else {
      kept.push_back(k);
    }
  }
  // kept is ordered coarse to fine.
  while (kept.size() >= 3) {
    const std::size_t a = kept[0], b = kept[1];
    const std::size_t y = kept[kept.size() - 2], z = kept.back();
    const Real coarse = local_order(ladder[a], ladder[b]);
    const Real fine = local_order(ladder[y], ladder[z]);
    if (std::abs(coarse - fine) <= rule.order_tolerance) break;
    fit.why_k[a] = LeftOut::pre_asymptotic;
    kept.erase(kept.begin());
  }
  while (kept.size() > rule.max_points) {
    fit.why_k[kept.front()] = LeftOut::coarse;
    kept.erase(kept.begin());
  }
  std::ostringstream why;
  const auto note = [&](LeftOut reason, const std::string& what) {
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < n; ++k) {
      if (fit.why_k[k] == reason) idx.push_back(k);
    }
    if (idx.empty()) return;
    if (why.tellp() > 0) why << "; ";
    why << what << " " << join(idx);
  };
  note(LeftOut::diverged, "diverged:");
  note(LeftOut::reference, "within 100x the reference's error:");
  note(LeftOut::rounding, "at the integrator's rounding:");
  note(LeftOut::pre_asymptotic, "pre-asymptotic:");
  note(LeftOut::coarse, "coarser than the " + std::to_string(rule.max_points) + " finest:");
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
    x.push_back(ladder[k].dt);
    y.push_back(ladder[k].error);
  }
  fit.ok = true;
  fit.order = log_log_slope(x, y);
  return fit;
}

}  // namespace odeval::runs

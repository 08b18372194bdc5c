// Least squares for the studies' growth laws.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace rot::studies {

struct LineFit {
  double slope = 0;
  double intercept = 0;
  std::size_t points = 0;
};

// Ordinary least squares y ≈ slope·x + intercept (needs ≥ 2 points with distinct x; with
// fewer, points < 2 is returned and the coefficients are 0). Centered sums for accuracy.
inline LineFit least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.points = x.size() < y.size() ? x.size() : y.size();
  if (f.points < 2 || x.size() != y.size()) return f;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx == 0) {
    f.points = 1;
    return f;
  }
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  return f;
}

// Growth law y ≈ a·n^p fitted in log–log space: returns p as slope and log(a) as intercept.
// Only points with n > 0 and finite y > 0 take part.
inline LineFit loglog_fit(const std::vector<double>& n, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < n.size() && i < y.size(); ++i) {
    if (n[i] > 0 && y[i] > 0 && std::isfinite(y[i])) {
      lx.push_back(std::log(n[i]));
      ly.push_back(std::log(y[i]));
    }
  }
  return least_squares(lx, ly);
}

}  // namespace rot::studies

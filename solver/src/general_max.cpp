#include "arcverify/solver/general_max.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace arcverify {
namespace {

constexpr double unit = std::numeric_limits<double>::epsilon() / 2;

struct Piece {
  double a, b;  // [a, b] within [0, 1]
  Eigen::VectorXd q, p;
  double error;  // rounding bound of every coefficient (Q's; P's is scaled alike)
  double p_error;
  double bound;  // upper bound of h on the piece
};

double max_abs(const Eigen::VectorXd& v) {
  return v.cwiseAbs().maxCoeff();
}

struct Range {
  double lo, hi;
};

Range range_of(const Eigen::VectorXd& v, double error) {
  return {v.minCoeff() - error, v.maxCoeff() + error};
}

Range times(Range x, Range y) {
  const double a = x.lo * y.lo, b = x.lo * y.hi, c = x.hi * y.lo, d = x.hi * y.hi;
  return {std::min({a, b, c, d}), std::max({a, b, c, d})};
}

double magnitude(Range x) {
  return std::max(std::abs(x.lo), std::abs(x.hi));
}

// de Casteljau's value at 1/2 of a Bernstein form.
double value_at_half(const Eigen::VectorXd& v) {
  Eigen::VectorXd w = v;
  for (Eigen::Index level = 1; level < w.size(); ++level) {
    for (Eigen::Index i = 0; i + level < w.size(); ++i) w(i) = 0.5 * (w(i) + w(i + 1));
  }
  return w(0);
}

// Two enclosures of h on the piece, the smaller taken: the direct one, (max |P|)^2 + (max |Q|)^4,
// loose by O(w) near a maximum; and the mean-value one, h(mid) + max |h'| w / 2 with
// h' = 2 P (P' + 2 Q^3) enclosed in interval arithmetic, loose by O(w (w + distance to the
// maximum)), so that only O(1) pieces per level stay open.
double piece_bound(const Piece& piece) {
  const Range q = range_of(piece.q, piece.error), p = range_of(piece.p, piece.p_error);
  const double qm = magnitude(q), pm = magnitude(p);
  const double direct = (pm * pm + qm * qm * qm * qm) * (1.0 + 8 * unit);
  if (piece.p.size() < 2) return direct;
  const Eigen::Index d = piece.p.size() - 1;
  const Eigen::VectorXd dp =
      static_cast<double>(d) * (piece.p.tail(d) - piece.p.head(d)) / (piece.b - piece.a);
  const Range dp_range = range_of(dp, 2.0 * d * piece.p_error / (piece.b - piece.a));
  const Range q3 = times(times(q, q), q);
  const Range inner{dp_range.lo + 2 * q3.lo, dp_range.hi + 2 * q3.hi};
  const double slope = 2.0 * magnitude(times(p, inner)) * (1.0 + 16 * unit);
  const double qh = std::abs(value_at_half(piece.q)) + piece.error;
  const double ph = std::abs(value_at_half(piece.p)) + piece.p_error;
  const double mean_value =
      (ph * ph + qh * qh * qh * qh) * (1.0 + 8 * unit) + slope * 0.5 * (piece.b - piece.a);
  return std::min(direct, mean_value);
}

// de Casteljau at 1/2: left and right halves, in place. Each level is a convex combination,
// so each coefficient's rounding grows by at most unit times the largest magnitude per level.
void split(const Eigen::VectorXd& v, Eigen::VectorXd& left, Eigen::VectorXd& right) {
  const Eigen::Index d = v.size() - 1;
  Eigen::VectorXd w = v;
  left.resize(d + 1);
  right.resize(d + 1);
  left(0) = w(0);
  right(d) = w(d);
  for (Eigen::Index level = 1; level <= d; ++level) {
    for (Eigen::Index i = 0; i + level <= d; ++i) w(i) = 0.5 * (w(i) + w(i + 1));
    left(level) = w(0);
    right(d - level) = w(d - level);
  }
}

// What the coefficients' rounding can add to the piece's bound of h.
double rounding_in_h(const Piece& piece) {
  const double q = max_abs(piece.q) + piece.error;
  const double p = max_abs(piece.p) + piece.p_error;
  return 2 * p * piece.p_error + 4 * q * q * q * piece.error + 8 * unit * (p * p + q * q * q * q);
}

// h at the piece's left end, from its first coefficients (exact evaluations), minus rounding.
double value_at_left(const Piece& piece) {
  const double q = std::max(0.0, std::abs(piece.q(0)) - piece.error);
  const double p = std::max(0.0, std::abs(piece.p(0)) - piece.p_error);
  return (p * p + q * q * q * q) * (1.0 - 8 * unit);
}

}  // namespace

GeneralMax certified_general_max(const GeneralBasis& basis, const Eigen::VectorXd& c, double kappa,
                                 double rel_tol) {
  const BernsteinForm form = basis.bernstein(c);
  auto lower_bound = [](const Piece& x, const Piece& y) { return x.bound < y.bound; };
  std::priority_queue<Piece, std::vector<Piece>, decltype(lower_bound)> open(lower_bound);
  Piece whole{0.0, 1.0, form.q, form.p, form.q_error, form.p_error, 0.0};
  whole.bound = piece_bound(whole);
  GeneralMax out;
  // The ends are evaluations: tau = 0 the first coefficients, tau = 1 the last.
  double best = value_at_left(whole);
  Piece at_one{1.0, 1.0, form.q.tail(1), form.p.tail(1), form.q_error, form.p_error, 0.0};
  if (value_at_left(at_one) > best) best = value_at_left(at_one), out.tau = 1.0;
  open.push(std::move(whole));
  out.pieces = 1;
  double floor_limited = 0.0;  // the largest bound of a piece rounding kept from splitting
  const double d = static_cast<double>(basis.degree());
  while (!open.empty() && out.pieces < limits::general_max_pieces) {
    if (open.top().bound <= best * (1.0 + rel_tol)) break;  // so is every other bound
    Piece top = open.top();
    open.pop();
    if (top.bound - best <= 2 * rounding_in_h(top)) {
      floor_limited = std::max(floor_limited, top.bound);
      continue;
    }
    const double mid = 0.5 * (top.a + top.b);
    Piece left{top.a,
               mid,
               {},
               {},
               top.error + d * unit * (max_abs(top.q) + top.error),
               top.p_error + d * unit * (max_abs(top.p) + top.p_error),
               0.0};
    Piece right{mid, top.b, {}, {}, left.error, left.p_error, 0.0};
    split(top.q, left.q, right.q);
    split(top.p, left.p, right.p);
    const double at_mid = value_at_left(right);
    if (at_mid > best) best = at_mid, out.tau = mid;
    for (Piece* piece : {&left, &right}) {
      piece->bound = piece_bound(*piece);
      // A piece below the best value's tolerance stays below it: dropped.
      if (piece->bound > best * (1.0 + rel_tol)) open.push(std::move(*piece));
    }
    out.pieces += 2;
  }
  double upper = std::max(best * (1.0 + rel_tol), floor_limited);
  if (!open.empty()) upper = std::max(upper, open.top().bound);
  out.ratio = std::sqrt(best) / kappa;
  out.upper_ratio = std::sqrt(upper) / kappa * (1.0 + 4 * unit);
  return out;
}

double feasibility_scale(const GeneralMax& max) {
  return max.upper_ratio > 1.0 ? (1.0 / max.upper_ratio) * (1.0 - 4 * unit) : 1.0;
}

}  // namespace arcverify

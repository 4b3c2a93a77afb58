#include "cganrrt/planner/steering.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
constexpr double kHalfPi = kPi / 2;
// Tolerances of the closed-form words (in units of the turning radius).
constexpr double kZero = 1e-12;
// A candidate word whose end misses the goal by more than this is dropped (a numerical corner
// case of the closed forms), so a curve returned always ends at the goal.
constexpr double kEndTolerance = 1e-6;

using Kind = CurveSegment::Kind;
constexpr Kind kL = CurveSegment::kLeft;
constexpr Kind kS = CurveSegment::kStraight;
constexpr Kind kR = CurveSegment::kRight;

// To (-pi, pi], as the Reeds-Shepp formulas expect. The words' angles are sums of a few angles
// in (-pi, pi], so one or two turns bring them home; fmod only for the rest.
double mod_pi(double a) {
  if (a > -kPi && a <= kPi) return a;
  if (a > -3 * kPi && a <= 3 * kPi) return a > 0 ? a - kTwoPi : a + kTwoPi;
  double v = std::fmod(a, kTwoPi);
  if (v <= -kPi) {
    v += kTwoPi;
  } else if (v > kPi) {
    v -= kTwoPi;
  }
  return v;
}
// To [0, 2 pi), as the Dubins formulas expect.
double mod_two_pi(double a) {
  if (a >= 0 && a < kTwoPi) return a;
  if (a >= -kTwoPi && a < 2 * kTwoPi) {
    const double v = a < 0 ? a + kTwoPi : a - kTwoPi;
    return v < kTwoPi ? v : 0.0;  // a = -0 or a tiny negative rounds to 2 pi
  }
  const double v = std::fmod(a, kTwoPi);
  return v < 0 ? v + kTwoPi : v;
}

// The goal of a word in the start's frame, with what the words share computed once per goal (the
// words are evaluated 48 times per pair, under four symmetries): the sine and cosine of its
// heading, and the two circle centres the formulas measure, left = (x - sin phi, y - 1 + cos phi)
// and right = (x + sin phi, y - 1 - cos phi), in polar form.
struct Goal {
  double x, y, phi, sin_phi, cos_phi;
  double xi_l, eta_l, rho_l, theta_l;
  double xi_r, eta_r, rho_r, theta_r;

  Goal(double x_, double y_, double phi_, double sin_phi_, double cos_phi_)
      : x(x_), y(y_), phi(phi_), sin_phi(sin_phi_), cos_phi(cos_phi_) {
    xi_l = x - sin_phi;
    eta_l = y - 1.0 + cos_phi;
    rho_l = std::sqrt(xi_l * xi_l + eta_l * eta_l);
    theta_l = std::atan2(eta_l, xi_l);
    xi_r = x + sin_phi;
    eta_r = y - 1.0 - cos_phi;
    rho_r = std::sqrt(xi_r * xi_r + eta_r * eta_r);
    theta_r = std::atan2(eta_r, xi_r);
  }
  Goal flipped() const { return {-x, y, -phi, -sin_phi, cos_phi}; }    // time-flip
  Goal reflected() const { return {x, -y, -phi, -sin_phi, cos_phi}; }  // reflection
  Goal both() const { return {-x, -y, phi, sin_phi, cos_phi}; }
};

// The end of a unit-radius curve driven from the origin with heading 0; the heading's sine and
// cosine are carried from piece to piece, one sincos an arc.
Pose2 integrate(const Curve& c) {
  Pose2 p;
  double sin_yaw = 0.0, cos_yaw = 1.0;
  for (std::size_t i = 0; i < c.count; ++i) {
    const double t = c.segments[i].length;
    if (c.segments[i].kind == kS) {
      p.x += t * cos_yaw;
      p.y += t * sin_yaw;
      continue;
    }
    const double side = c.segments[i].kind == kL ? 1.0 : -1.0;  // left turns raise the yaw
    p.yaw += side * t;
    const double s = std::sin(p.yaw), co = std::cos(p.yaw);
    p.x += side * (s - sin_yaw);
    p.y += side * (cos_yaw - co);
    sin_yaw = s;
    cos_yaw = co;
  }
  return p;
}

// Collects candidate words (unit radius) and gives the shortest that really ends at the goal.
// A word is checked by integrating it, which costs more than solving it, so the kKept shortest
// offers are kept in offer order among equal lengths and checked shortest first when asked;
// only when none of them ends at the goal (never seen) does the caller offer every word again
// to a Best that checks each offer as it comes (`eager`). Both give the same word.
class Best {
 public:
  Best(double x, double y, double phi, bool eager = false)
      : x_(x), y_(y), phi_(phi), eager_(eager) {}

  void offer(std::initializer_list<CurveSegment> segments) {
    Curve c;
    for (const CurveSegment& s : segments) {
      if (std::fabs(s.length) <= kZero) continue;  // a zero-length piece is no piece
      c.segments[c.count++] = s;
      c.length += std::fabs(s.length);
    }
    if (eager_) {
      if (c.length < kept_[0].length && ends_at_goal(c)) kept_[0] = c;
      return;
    }
    if (!(c.length < kept_[kKept - 1].length)) return;
    std::size_t i = kKept - 1;
    for (; i > 0 && kept_[i - 1].length > c.length; --i) kept_[i] = kept_[i - 1];
    kept_[i] = c;
  }
  // The shortest checked word; nullptr when none of the kept ones ends at the goal.
  const Curve* curve() const {
    if (eager_) return &kept_[0];
    for (const Curve& c : kept_) {
      if (std::isinf(c.length)) break;
      if (ends_at_goal(c)) return &c;
    }
    return nullptr;
  }

 private:
  static constexpr std::size_t kKept = 4;
  bool ends_at_goal(const Curve& c) const {
    const Pose2 end = integrate(c);
    return (end.x - x_) * (end.x - x_) + (end.y - y_) * (end.y - y_) <=
               kEndTolerance * kEndTolerance &&
           std::fabs(wrap_angle(end.yaw - phi_)) <= kEndTolerance;
  }
  double x_, y_, phi_;
  bool eager_;
  std::array<Curve, kKept> kept_ = [] {
    std::array<Curve, kKept> a;
    for (Curve& c : a) c.length = std::numeric_limits<double>::infinity();
    return a;
  }();
};

// The shortest word `offer_all` offers that ends at the goal (see Best).
template <class OfferAll>
Curve shortest_word(double x, double y, double phi, OfferAll offer_all) {
  Best lazy(x, y, phi);
  offer_all(lazy);
  if (const Curve* c = lazy.curve()) return *c;
  Best eager(x, y, phi, /*eager=*/true);
  offer_all(eager);
  return *eager.curve();
}

// ---- Reeds-Shepp (Reeds & Shepp 1990, formulas 8.1-8.11), unit radius, start at the origin.

void tau_omega(double u, double v, double xi, double eta, double phi, double& tau, double& omega) {
  const double delta = mod_pi(u - v);
  const double a = std::sin(u) - std::sin(delta);
  const double b = std::cos(u) - std::cos(delta) - 1.0;
  const double t1 = std::atan2(eta * a - xi * b, xi * a + eta * b);
  const double t2 = 2.0 * (std::cos(delta) - std::cos(v) - std::cos(u)) + 3.0;
  tau = t2 < 0 ? mod_pi(t1 + kPi) : mod_pi(t1);
  omega = mod_pi(tau - u + v - phi);
}

bool lp_sp_lp(const Goal& g, double& t, double& u, double& v) {
  u = g.rho_l;
  t = g.theta_l;
  if (t < -kZero) return false;
  v = mod_pi(g.phi - t);
  return v >= -kZero;
}

bool lp_sp_rp(const Goal& g, double& t, double& u, double& v) {
  const double r2 = g.rho_r * g.rho_r;
  if (r2 < 4.0) return false;
  u = std::sqrt(r2 - 4.0);
  t = mod_pi(g.theta_r + std::atan2(2.0, u));
  v = mod_pi(t - g.phi);
  return t >= -kZero && v >= -kZero;
}

bool lp_rm_l(const Goal& g, double& t, double& u, double& v) {
  const double r = g.rho_l;
  if (r > 4.0) return false;
  u = -2.0 * std::asin(0.25 * r);
  t = mod_pi(g.theta_l + 0.5 * u + kPi);
  v = mod_pi(g.phi - t + u);
  return t >= -kZero && u <= kZero;
}

bool lp_rup_lum_rm(const Goal& g, double& t, double& u, double& v) {
  const double rho = 0.25 * (2.0 + g.rho_r);
  if (rho > 1.0) return false;
  u = std::acos(rho);
  tau_omega(u, -u, g.xi_r, g.eta_r, g.phi, t, v);
  return t >= -kZero && v <= kZero;
}

bool lp_rum_lum_rp(const Goal& g, double& t, double& u, double& v) {
  const double rho = (20.0 - g.xi_r * g.xi_r - g.eta_r * g.eta_r) / 16.0;
  if (rho < 0 || rho > 1) return false;
  u = -std::acos(rho);
  if (u < -kHalfPi) return false;
  tau_omega(u, u, g.xi_r, g.eta_r, g.phi, t, v);
  return t >= -kZero && v >= -kZero;
}

bool lp_rm_sm_lm(const Goal& g, double& t, double& u, double& v) {
  const double rho = g.rho_l;
  if (rho < 2.0) return false;
  const double r = std::sqrt(rho * rho - 4.0);
  u = 2.0 - r;
  t = mod_pi(g.theta_l + std::atan2(r, -2.0));
  v = mod_pi(g.phi - kHalfPi - t);
  return t >= -kZero && u <= kZero && v <= kZero;
}

bool lp_rm_sm_rm(const Goal& g, double& t, double& u, double& v) {
  const double rho = g.rho_r;
  if (rho < 2.0) return false;
  t = std::atan2(g.xi_r, -g.eta_r);
  u = 2.0 - rho;
  v = mod_pi(t + kHalfPi - g.phi);
  return t >= -kZero && u <= kZero && v <= kZero;
}

bool lp_rm_s_lm_rp(const Goal& g, double& t, double& u, double& v) {
  const double xi = g.xi_r, eta = g.eta_r, rho = g.rho_r;
  if (rho < 2.0) return false;
  u = 4.0 - std::sqrt(rho * rho - 4.0);
  if (u > kZero) return false;
  t = mod_pi(std::atan2((4.0 - u) * xi - 2.0 * eta, -2.0 * xi + (u - 4.0) * eta));
  v = mod_pi(t - g.phi);
  return t >= -kZero && v >= -kZero;
}

using Word = bool (*)(const Goal&, double&, double&, double&);

// Offers a word under the four symmetries of the problem: as is, time-flipped (x -> -x,
// phi -> -phi, lengths negated: `offer` gets f = -1), reflected (y -> -y, phi -> -phi, left and
// right exchanged: `offer` gets l = R, r = L) and both; `g` holds the goal under each, in that
// order (Symmetric).
using Symmetric = std::array<Goal, 4>;
Symmetric symmetric(const Goal& g) { return {g, g.flipped(), g.reflected(), g.both()}; }

template <class Offer>
void symmetries(Best& best, Word word, const Symmetric& g, Offer offer) {
  double t = 0, u = 0, v = 0;
  if (word(g[0], t, u, v)) offer(best, t, u, v, 1.0, kL, kR);
  if (word(g[1], t, u, v)) offer(best, t, u, v, -1.0, kL, kR);
  if (word(g[2], t, u, v)) offer(best, t, u, v, 1.0, kR, kL);
  if (word(g[3], t, u, v)) offer(best, t, u, v, -1.0, kR, kL);
}

void reeds_shepp_words(Best& best, double x, double y, double phi) {
  // The backward forms: the same words solved for the reversed problem, segments reversed.
  const double sp = std::sin(phi);
  const double cp = std::cos(phi);
  const Symmetric g = symmetric(Goal(x, y, phi, sp, cp));
  const Symmetric back = symmetric(Goal(x * cp + y * sp, x * sp - y * cp, phi, sp, cp));
  // CSC
  symmetries(best, lp_sp_lp, g, [](Best& b, double t, double u, double v, double f, Kind l, Kind) {
    b.offer({{l, f * t}, {kS, f * u}, {l, f * v}});
  });
  symmetries(best, lp_sp_rp, g,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * t}, {kS, f * u}, {r, f * v}});
             });
  // CCC
  symmetries(best, lp_rm_l, g, [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
    b.offer({{l, f * t}, {r, f * u}, {l, f * v}});
  });
  symmetries(best, lp_rm_l, back,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * v}, {r, f * u}, {l, f * t}});
             });
  // CCCC
  symmetries(best, lp_rup_lum_rm, g,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * t}, {r, f * u}, {l, -f * u}, {r, f * v}});
             });
  symmetries(best, lp_rum_lum_rp, g,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * t}, {r, f * u}, {l, f * u}, {r, f * v}});
             });
  // CCSC
  symmetries(best, lp_rm_sm_lm, g,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * t}, {r, -f * kHalfPi}, {kS, f * u}, {l, f * v}});
             });
  symmetries(best, lp_rm_sm_rm, g,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * t}, {r, -f * kHalfPi}, {kS, f * u}, {r, f * v}});
             });
  symmetries(best, lp_rm_sm_lm, back,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * v}, {kS, f * u}, {r, -f * kHalfPi}, {l, f * t}});
             });
  symmetries(best, lp_rm_sm_rm, back,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{r, f * v}, {kS, f * u}, {r, -f * kHalfPi}, {l, f * t}});
             });
  // CCSCC
  symmetries(best, lp_rm_s_lm_rp, g,
             [](Best& b, double t, double u, double v, double f, Kind l, Kind r) {
               b.offer({{l, f * t}, {r, -f * kHalfPi}, {kS, f * u}, {l, -f * kHalfPi}, {r, f * v}});
             });
}

Curve reeds_shepp(double x, double y, double phi) {
  return shortest_word(x, y, phi, [&](Best& best) { reeds_shepp_words(best, x, y, phi); });
}

// ---- Dubins (1957): the six words CSC and CCC, forward only, unit radius.

void dubins_words(Best& best, double x, double y, double phi) {
  // In the frame of the line from start to goal: the start's heading a = -theta, the goal's
  // b = phi - theta. Their sines and cosines come from the line's direction (x, y) / d and phi's.
  const double d = std::sqrt(x * x + y * y);
  const double theta = d > 0 ? std::atan2(y, x) : 0.0;
  const double a = mod_two_pi(-theta);
  const double b = mod_two_pi(phi - theta);
  const double ct = d > 0 ? x / d : 1.0, st = d > 0 ? y / d : 0.0;
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double sa = -st, ca = ct;
  const double sb = sp * ct - cp * st, cb = cp * ct + sp * st;
  const double cab = cp;  // cos(a - b)
  // The angles RSR and RLR share, and LSL and LRL (atan2 is odd in its first argument).
  const double right_tmp = std::atan2(ca - cb, d - sa + sb);
  const double left_tmp = std::atan2(cb - ca, d + sa - sb);
  // LSL
  if (const double p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb); p2 >= 0) {
    best.offer(
        {{kL, mod_two_pi(left_tmp - a)}, {kS, std::sqrt(p2)}, {kL, mod_two_pi(b - left_tmp)}});
  }
  // RSR
  if (const double p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa); p2 >= 0) {
    best.offer(
        {{kR, mod_two_pi(a - right_tmp)}, {kS, std::sqrt(p2)}, {kR, mod_two_pi(right_tmp - b)}});
  }
  // LSR
  if (const double p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb); p2 >= 0) {
    const double p = std::sqrt(p2);
    const double tmp = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    best.offer({{kL, mod_two_pi(tmp - a)}, {kS, p}, {kR, mod_two_pi(tmp - b)}});
  }
  // RSL
  if (const double p2 = -2 + d * d + 2 * cab - 2 * d * (sa + sb); p2 >= 0) {
    const double p = std::sqrt(p2);
    const double tmp = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    best.offer({{kR, mod_two_pi(a - tmp)}, {kS, p}, {kL, mod_two_pi(b - tmp)}});
  }
  // RLR
  if (const double c = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8; std::fabs(c) <= 1) {
    const double p = mod_two_pi(kTwoPi - std::acos(c));
    const double t = mod_two_pi(a - right_tmp + p / 2);
    best.offer({{kR, t}, {kL, p}, {kR, mod_two_pi(a - b - t + p)}});
  }
  // LRL
  if (const double c = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8; std::fabs(c) <= 1) {
    const double p = mod_two_pi(kTwoPi - std::acos(c));
    const double t = mod_two_pi(-a + left_tmp + p / 2);
    best.offer({{kL, t}, {kR, p}, {kL, mod_two_pi(b - a - t + p)}});
  }
}

Curve dubins(double x, double y, double phi) {
  return shortest_word(x, y, phi, [&](Best& best) { dubins_words(best, x, y, phi); });
}

}  // namespace

double wrap_angle(double a) {
  if (a >= -kPi && a < kPi) return a;
  if (a >= kPi && a < 3 * kPi) return a - kTwoPi;
  if (a >= -3 * kPi && a < -kPi) return a + kTwoPi;
  double v = std::fmod(a + kPi, kTwoPi);
  if (v < 0) v += kTwoPi;
  return v - kPi;
}

CarSteering::CarSteering(Motion motion, double turning_radius)
    : motion_(motion), radius_(turning_radius) {
  CGANRRT_CHECK(turning_radius > 0 && std::isfinite(turning_radius),
                "turning_radius must be positive and finite, got " << turning_radius);
}

Curve CarSteering::shortest(const Pose2& from, const Pose2& to) const {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double c = std::cos(from.yaw);
  const double s = std::sin(from.yaw);
  // The goal in the start's frame, in units of the turning radius.
  const double x = (c * dx + s * dy) / radius_;
  const double y = (-s * dx + c * dy) / radius_;
  const double phi = wrap_angle(to.yaw - from.yaw);
  Curve curve = motion_ == Motion::kDubins ? dubins(x, y, phi) : reeds_shepp(x, y, phi);
  if (curve.count == 0 && (std::fabs(x) > kEndTolerance || std::fabs(y) > kEndTolerance ||
                           std::fabs(phi) > kEndTolerance)) {
    // Not reached by any word (cannot happen for these complete word sets; kept as a guard).
    curve.length = std::numeric_limits<double>::infinity();
    return curve;
  }
  curve.length = 0;
  for (std::size_t i = 0; i < curve.count; ++i) {
    curve.segments[i].length *= radius_;
    curve.length += std::fabs(curve.segments[i].length);
  }
  return curve;
}

Pose2 CarSteering::pose_at(const Pose2& from, const Curve& curve, double s, int* gear) const {
  Pose2 p = from;
  double left = s;
  int g = 1;
  for (std::size_t i = 0; i < curve.count && left > 0; ++i) {
    const CurveSegment& seg = curve.segments[i];
    const double len = std::fabs(seg.length);
    const double part = std::min(len, left);
    left -= part;
    const double sign = seg.length < 0 ? -1.0 : 1.0;
    g = static_cast<int>(sign);
    const double arc = sign * part;  // signed arc length
    switch (seg.kind) {
      case kL: {
        const double dt = arc / radius_;
        p.x += radius_ * (std::sin(p.yaw + dt) - std::sin(p.yaw));
        p.y += radius_ * (-std::cos(p.yaw + dt) + std::cos(p.yaw));
        p.yaw += dt;
        break;
      }
      case kR: {
        const double dt = arc / radius_;
        p.x += radius_ * (-std::sin(p.yaw - dt) + std::sin(p.yaw));
        p.y += radius_ * (std::cos(p.yaw - dt) - std::cos(p.yaw));
        p.yaw -= dt;
        break;
      }
      case kS:
        p.x += arc * std::cos(p.yaw);
        p.y += arc * std::sin(p.yaw);
        break;
    }
  }
  if (gear != nullptr) *gear = g;
  p.yaw = wrap_angle(p.yaw);
  return p;
}

}  // namespace cganrrt::planner

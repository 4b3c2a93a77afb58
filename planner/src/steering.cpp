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

// To (-pi, pi], as the Reeds-Shepp formulas expect.
double mod_pi(double a) {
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
  double v = std::fmod(a, kTwoPi);
  return v < 0 ? v + kTwoPi : v;
}

void polar(double x, double y, double& r, double& theta) {
  r = std::sqrt(x * x + y * y);
  theta = std::atan2(y, x);
}

// The goal of a word in the start's frame, with the sine and cosine of its heading computed once
// (the words are evaluated 48 times per pair, under four symmetries).
struct Goal {
  double x, y, phi, sin_phi, cos_phi;
  Goal flipped() const { return {-x, y, -phi, -sin_phi, cos_phi}; }    // time-flip
  Goal reflected() const { return {x, -y, -phi, -sin_phi, cos_phi}; }  // reflection
  Goal both() const { return {-x, -y, phi, sin_phi, cos_phi}; }
};

// The end of a unit-radius curve driven from the origin with heading 0.
Pose2 integrate(const Curve& c) {
  Pose2 p;
  for (std::size_t i = 0; i < c.count; ++i) {
    const double t = c.segments[i].length;
    switch (c.segments[i].kind) {
      case kL:
        p.x += std::sin(p.yaw + t) - std::sin(p.yaw);
        p.y += -std::cos(p.yaw + t) + std::cos(p.yaw);
        p.yaw += t;
        break;
      case kR:
        p.x += -std::sin(p.yaw - t) + std::sin(p.yaw);
        p.y += std::cos(p.yaw - t) - std::cos(p.yaw);
        p.yaw -= t;
        break;
      case kS:
        p.x += t * std::cos(p.yaw);
        p.y += t * std::sin(p.yaw);
        break;
    }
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
    return std::hypot(end.x - x_, end.y - y_) <= kEndTolerance &&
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
  const double x = g.x, y = g.y, phi = g.phi;
  polar(x - g.sin_phi, y - 1.0 + g.cos_phi, u, t);
  if (t < -kZero) return false;
  v = mod_pi(phi - t);
  return v >= -kZero;
}

bool lp_sp_rp(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  double r = 0, t1 = 0;
  polar(x + g.sin_phi, y - 1.0 - g.cos_phi, r, t1);
  const double r2 = r * r;
  if (r2 < 4.0) return false;
  u = std::sqrt(r2 - 4.0);
  t = mod_pi(t1 + std::atan2(2.0, u));
  v = mod_pi(t - phi);
  return t >= -kZero && v >= -kZero;
}

bool lp_rm_l(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x - g.sin_phi;
  const double eta = y - 1.0 + g.cos_phi;
  double r = 0, theta = 0;
  polar(xi, eta, r, theta);
  if (r > 4.0) return false;
  u = -2.0 * std::asin(0.25 * r);
  t = mod_pi(theta + 0.5 * u + kPi);
  v = mod_pi(phi - t + u);
  return t >= -kZero && u <= kZero;
}

bool lp_rup_lum_rm(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sin_phi;
  const double eta = y - 1.0 - g.cos_phi;
  const double rho = 0.25 * (2.0 + std::sqrt(xi * xi + eta * eta));
  if (rho > 1.0) return false;
  u = std::acos(rho);
  tau_omega(u, -u, xi, eta, phi, t, v);
  return t >= -kZero && v <= kZero;
}

bool lp_rum_lum_rp(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sin_phi;
  const double eta = y - 1.0 - g.cos_phi;
  const double rho = (20.0 - xi * xi - eta * eta) / 16.0;
  if (rho < 0 || rho > 1) return false;
  u = -std::acos(rho);
  if (u < -kHalfPi) return false;
  tau_omega(u, u, xi, eta, phi, t, v);
  return t >= -kZero && v >= -kZero;
}

bool lp_rm_sm_lm(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x - g.sin_phi;
  const double eta = y - 1.0 + g.cos_phi;
  double rho = 0, theta = 0;
  polar(xi, eta, rho, theta);
  if (rho < 2.0) return false;
  const double r = std::sqrt(rho * rho - 4.0);
  u = 2.0 - r;
  t = mod_pi(theta + std::atan2(r, -2.0));
  v = mod_pi(phi - kHalfPi - t);
  return t >= -kZero && u <= kZero && v <= kZero;
}

bool lp_rm_sm_rm(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sin_phi;
  const double eta = y - 1.0 - g.cos_phi;
  double rho = 0, theta = 0;
  polar(-eta, xi, rho, theta);
  if (rho < 2.0) return false;
  t = theta;
  u = 2.0 - rho;
  v = mod_pi(t + kHalfPi - phi);
  return t >= -kZero && u <= kZero && v <= kZero;
}

bool lp_rm_s_lm_rp(const Goal& g, double& t, double& u, double& v) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sin_phi;
  const double eta = y - 1.0 - g.cos_phi;
  double rho = 0, theta = 0;
  polar(xi, eta, rho, theta);
  if (rho < 2.0) return false;
  u = 4.0 - std::sqrt(rho * rho - 4.0);
  if (u > kZero) return false;
  t = mod_pi(std::atan2((4.0 - u) * xi - 2.0 * eta, -2.0 * xi + (u - 4.0) * eta));
  v = mod_pi(t - phi);
  return t >= -kZero && v >= -kZero;
}

using Word = bool (*)(const Goal&, double&, double&, double&);

// Offers a word under the four symmetries of the problem: as is, time-flipped (x -> -x,
// phi -> -phi, lengths negated: `offer` gets f = -1), reflected (y -> -y, phi -> -phi, left and
// right exchanged: `offer` gets l = R, r = L) and both.
template <class Offer>
void symmetries(Best& best, Word word, const Goal& g, Offer offer) {
  double t = 0, u = 0, v = 0;
  if (word(g, t, u, v)) offer(best, t, u, v, 1.0, kL, kR);
  if (word(g.flipped(), t, u, v)) offer(best, t, u, v, -1.0, kL, kR);
  if (word(g.reflected(), t, u, v)) offer(best, t, u, v, 1.0, kR, kL);
  if (word(g.both(), t, u, v)) offer(best, t, u, v, -1.0, kR, kL);
}

void reeds_shepp_words(Best& best, double x, double y, double phi) {
  // The backward forms: the same words solved for the reversed problem, segments reversed.
  const double sp = std::sin(phi);
  const double cp = std::cos(phi);
  const Goal g{x, y, phi, sp, cp};
  const Goal back{x * cp + y * sp, x * sp - y * cp, phi, sp, cp};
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
  const double d = std::hypot(x, y);
  const double theta = d > 0 ? std::atan2(y, x) : 0.0;
  const double a = mod_two_pi(-theta);
  const double b = mod_two_pi(phi - theta);
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double cab = std::cos(a - b);
  // LSL
  if (const double p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb); p2 >= 0) {
    const double tmp = std::atan2(cb - ca, d + sa - sb);
    best.offer({{kL, mod_two_pi(tmp - a)}, {kS, std::sqrt(p2)}, {kL, mod_two_pi(b - tmp)}});
  }
  // RSR
  if (const double p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa); p2 >= 0) {
    const double tmp = std::atan2(ca - cb, d - sa + sb);
    best.offer({{kR, mod_two_pi(a - tmp)}, {kS, std::sqrt(p2)}, {kR, mod_two_pi(tmp - b)}});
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
    const double t = mod_two_pi(a - std::atan2(ca - cb, d - sa + sb) + p / 2);
    best.offer({{kR, t}, {kL, p}, {kR, mod_two_pi(a - b - t + p)}});
  }
  // LRL
  if (const double c = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8; std::fabs(c) <= 1) {
    const double p = mod_two_pi(kTwoPi - std::acos(c));
    const double t = mod_two_pi(-a - std::atan2(ca - cb, d + sa - sb) + p / 2);
    best.offer({{kL, t}, {kR, p}, {kL, mod_two_pi(b - a - t + p)}});
  }
}

Curve dubins(double x, double y, double phi) {
  return shortest_word(x, y, phi, [&](Best& best) { dubins_words(best, x, y, phi); });
}

}  // namespace

double wrap_angle(double a) {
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

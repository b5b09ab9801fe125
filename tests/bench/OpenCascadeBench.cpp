// planner::Nurbs and planner::ArcLengthTable against OpenCASCADE on the same curves and parameters:
// point + two derivatives per evaluation (Geom_BSplineCurve::D2), and the whole length to 1e-9
// (GCPnts_AbscissaPoint::Length). Differences and errors are counters, so tools/bench reads time and
// accuracy from the same run.
#include <benchmark/benchmark.h>

#include <BSplCLib.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <cmath>
#include <vector>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/Nurbs.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

constexpr double tolerance = 1e-9;

// OpenCASCADE splits our flat clamped knot vector into distinct knots and multiplicities itself.
Handle(Geom_BSplineCurve) to_occt(const Nurbs& c) {
  const int n = static_cast<int>(c.points().size());
  TColgp_Array1OfPnt poles(1, n);
  TColStd_Array1OfReal weights(1, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = c.points()[i];
    poles.SetValue(i + 1, gp_Pnt(p.x(), p.y(), p.z()));
    weights.SetValue(i + 1, c.weights()[i]);
  }
  TColStd_Array1OfReal sequence(1, static_cast<int>(c.knots().size()));
  for (std::size_t i = 0; i < c.knots().size(); ++i) sequence.SetValue(static_cast<int>(i) + 1, c.knots()[i]);
  const int distinct = BSplCLib::KnotsLength(sequence);
  TColStd_Array1OfReal knots(1, distinct);
  TColStd_Array1OfInteger mults(1, distinct);
  BSplCLib::Knots(sequence, knots, mults);
  return new Geom_BSplineCurve(poles, weights, knots, mults, c.degree());
}

// The quadratic Bezier (0,0,0), (100,200,0), (200,0,50): a parabola whose length has a closed form.
Nurbs parabola() { return Nurbs(2, {{0, 0, 0}, {100, 200, 0}, {200, 0, 50}}, {}, {0, 0, 0, 1, 1, 1}); }

// Length of B(t) on [0, 1] with B'(t) = A t + B: the integral of sqrt(a t^2 + b t + c) in closed form.
double parabola_length() {
  const Nurbs c = parabola();
  const auto& p = c.points();
  const Eigen::Matrix<long double, 3, 1> A = (2.0 * (p[2] - 2.0 * p[1] + p[0])).cast<long double>();
  const Eigen::Matrix<long double, 3, 1> B = (2.0 * (p[1] - p[0])).cast<long double>();
  const long double a = A.dot(A), b = 2 * A.dot(B), cc = B.dot(B);
  auto primitive = [&](long double t) {
    const long double q = std::sqrt(a * t * t + b * t + cc);
    return (2 * a * t + b) / (4 * a) * q +
           (4 * a * cc - b * b) / (8 * a * std::sqrt(a)) * std::log(2 * std::sqrt(a) * q + 2 * a * t + b);
  };
  return static_cast<double>(primitive(1) - primitive(0));
}

const Nurbs& curve(int id) {
  static const Nurbs curves[] = {yang_red_circle(), sample_cubic(), sample_rational_cubic(), parabola()};
  return curves[id];
}
const char* curve_name(int id) {
  static const char* names[] = {"circle_r200", "cubic", "rational_cubic", "parabola"};
  return names[id];
}

// The same 4096 parameters for both evaluators, spread over the whole range.
std::vector<double> parameters(const Nurbs& c) {
  std::vector<double> u(4096);
  for (std::size_t i = 0; i < u.size(); ++i)
    u[i] = c.u_begin() + (c.u_end() - c.u_begin()) * std::fmod(0.6180339887 * static_cast<double>(i), 1.0);
  return u;
}

// Largest difference of point, first and second derivative, relative to each one's size.
double max_relative_difference(const Nurbs& c) {
  const Handle(Geom_BSplineCurve) occt = to_occt(c);
  double worst = 0.0;
  for (double u : parameters(c)) {
    const CurveDerivatives d = c.derivatives(u, 2);
    gp_Pnt p;
    gp_Vec d1, d2;
    occt->D2(u, p, d1, d2);
    auto rel = [](const Eigen::Vector3d& ours, const gp_XYZ& peer) {
      const Eigen::Vector3d e(peer.X(), peer.Y(), peer.Z());
      return (ours - e).norm() / std::max(1.0, e.norm());
    };
    worst = std::max({worst, rel(d.point, p.XYZ()), rel(d.d1, d1.XYZ()), rel(d.d2, d2.XYZ())});
  }
  return worst;
}

void BM_NurbsD2Ours(benchmark::State& state) {
  const Nurbs& c = curve(static_cast<int>(state.range(0)));
  const std::vector<double> u = parameters(c);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(c.derivatives(u[i++ % u.size()], 2));
  state.counters["max_rel_diff"] = max_relative_difference(c);
  state.SetLabel(curve_name(static_cast<int>(state.range(0))));
}

void BM_NurbsD2Occt(benchmark::State& state) {
  const Nurbs& c = curve(static_cast<int>(state.range(0)));
  const Handle(Geom_BSplineCurve) occt = to_occt(c);
  const std::vector<double> u = parameters(c);
  gp_Pnt p;
  gp_Vec d1, d2;
  std::size_t i = 0;
  for (auto _ : state) {
    occt->D2(u[i++ % u.size()], p, d1, d2);
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(d2);
  }
  state.SetLabel(curve_name(static_cast<int>(state.range(0))));
}

// Curves 0 and 3 have a known length; for the others the counter is the difference to the peer.
double known_length(int id) { return id == 0 ? 2.0 * M_PI * 200.0 : id == 3 ? parabola_length() : NAN; }

double occt_length(const Nurbs& c) {
  const GeomAdaptor_Curve adaptor(to_occt(c));
  return GCPnts_AbscissaPoint::Length(adaptor, tolerance);
}

void report_length(benchmark::State& state, int id, double length) {
  state.counters["length_mm"] = length;
  const double known = known_length(id);
  if (!std::isnan(known)) state.counters["abs_error_mm"] = std::abs(length - known);
  state.SetLabel(curve_name(id));
}

void BM_ArcLengthOurs(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const Nurbs& c = curve(id);
  double length = 0.0;
  for (auto _ : state) {
    const ArcLengthTable table(c, ArcLengthTable::Options{.tolerance = tolerance});
    length = table.length();
    benchmark::DoNotOptimize(table.length());  // not `length`: GCC 12 miscompiles the lvalue form on a double
  }
  report_length(state, id, length);
  state.counters["diff_to_occt_mm"] = std::abs(length - occt_length(c));
}

void BM_ArcLengthOcct(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const GeomAdaptor_Curve adaptor(to_occt(curve(id)));
  double length = 0.0;
  for (auto _ : state) {
    length = GCPnts_AbscissaPoint::Length(adaptor, tolerance);
    benchmark::DoNotOptimize(length + 0.0);
  }
  report_length(state, id, length);
}

BENCHMARK(BM_NurbsD2Ours)->DenseRange(0, 3)->ArgName("curve");
BENCHMARK(BM_NurbsD2Occt)->DenseRange(0, 3)->ArgName("curve");
BENCHMARK(BM_ArcLengthOurs)->DenseRange(0, 3)->ArgName("curve")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArcLengthOcct)->DenseRange(0, 3)->ArgName("curve")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nurbsd::planner

BENCHMARK_MAIN();

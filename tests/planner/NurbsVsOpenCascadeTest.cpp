// Nurbs against OpenCASCADE's Geom_BSplineCurve, an evaluator nobody here wrote: points and the first,
// second and third derivatives at thousands of parameters, rational and not, degrees 1 to 5.

#include <gtest/gtest.h>

#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <iostream>
#include <random>

#include "planner/geometry/Nurbs.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

Handle(Geom_BSplineCurve) to_occt(const Nurbs& c) {
  const int n = static_cast<int>(c.points().size());
  TColgp_Array1OfPnt poles(1, n);
  TColStd_Array1OfReal weights(1, n);
  for (int i = 0; i < n; ++i) {
    poles.SetValue(i + 1, gp_Pnt(c.points()[i].x(), c.points()[i].y(), c.points()[i].z()));
    weights.SetValue(i + 1, c.weights()[i]);
  }
  std::vector<double> distinct;
  std::vector<int> mults;
  for (double k : c.knots()) {
    if (!distinct.empty() && distinct.back() == k) {
      ++mults.back();
    } else {
      distinct.push_back(k);
      mults.push_back(1);
    }
  }
  TColStd_Array1OfReal knots(1, static_cast<int>(distinct.size()));
  TColStd_Array1OfInteger multiplicities(1, static_cast<int>(distinct.size()));
  for (std::size_t i = 0; i < distinct.size(); ++i) {
    knots.SetValue(static_cast<int>(i) + 1, distinct[i]);
    multiplicities.SetValue(static_cast<int>(i) + 1, mults[i]);
  }
  return new Geom_BSplineCurve(poles, weights, knots, multiplicities, c.degree());
}

Eigen::Vector3d eig(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Eigen::Vector3d eig(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

// A random clamped NURBS: degree p, interior knots with multiplicities up to p, weights 0.2..5.
Nurbs random_nurbs(std::mt19937& rng, int p) {
  std::uniform_real_distribution<double> coord(-100, 100), weight(0.2, 5.0), knot(0.0, 1.0);
  std::uniform_int_distribution<int> interior_count(0, 6), multiplicity(1, p);
  std::vector<double> interior;
  for (int i = interior_count(rng); i > 0; --i) {
    const double k = knot(rng);
    for (int m = multiplicity(rng); m > 0; --m) interior.push_back(k);
  }
  std::sort(interior.begin(), interior.end());
  std::vector<double> knots(p + 1, -2.0);  // a range other than [0, 1]
  for (double k : interior) knots.push_back(-2.0 + 5.0 * k);
  knots.insert(knots.end(), p + 1, 3.0);
  const std::size_t n = knots.size() - p - 1;
  std::vector<Eigen::Vector3d> points(n);
  std::vector<double> weights(n);
  for (std::size_t i = 0; i < n; ++i) {
    points[i] = {coord(rng), coord(rng), coord(rng)};
    weights[i] = weight(rng);
  }
  return Nurbs(p, points, weights, knots);
}

struct Worst {
  double point = 0, d1 = 0, d2 = 0, d3 = 0;
};

// Relative to the size of the derivative at that parameter.
Worst compare(const Nurbs& c, std::mt19937& rng, int samples) {
  const Handle(Geom_BSplineCurve) occt = to_occt(c);
  std::uniform_real_distribution<double> param(c.u_begin(), c.u_end());
  Worst w;
  for (int i = 0; i < samples; ++i) {
    const double u = i == 0 ? c.u_begin() : i == 1 ? c.u_end() : param(rng);
    gp_Pnt p;
    gp_Vec v1, v2, v3;
    occt->D3(u, p, v1, v2, v3);
    const auto d = c.derivatives(u, 3);
    w.point = std::max(w.point, (d.point - eig(p)).norm() / std::max(1.0, eig(p).norm()));
    w.d1 = std::max(w.d1, (d.d1 - eig(v1)).norm() / std::max(1.0, eig(v1).norm()));
    w.d2 = std::max(w.d2, (d.d2 - eig(v2)).norm() / std::max(1.0, eig(v2).norm()));
    w.d3 = std::max(w.d3, (d.d3 - eig(v3)).norm() / std::max(1.0, eig(v3).norm()));
  }
  return w;
}

void expect_close(const Worst& w, const std::string& what) {
  EXPECT_LT(w.point, 1e-12) << what;
  EXPECT_LT(w.d1, 1e-11) << what;
  EXPECT_LT(w.d2, 1e-10) << what;
  EXPECT_LT(w.d3, 1e-9) << what;
}

TEST(NurbsVsOpenCascade, ReferenceCurvesAgree) {
  std::mt19937 rng(7);
  for (const auto& [name, curve] : {std::pair{"paper circle", yang_red_circle()}, {"cubic", sample_cubic()},
                                    {"rational cubic", sample_rational_cubic()}}) {
    const Worst w = compare(curve, rng, 5000);
    std::cout << name << ": worst relative difference point " << w.point << ", d1 " << w.d1 << ", d2 " << w.d2
              << ", d3 " << w.d3 << "\n";
    expect_close(w, name);
  }
}

TEST(NurbsVsOpenCascade, RandomRationalCurvesOfEveryDegreeAgree) {
  std::mt19937 rng(2026);
  for (int p = 1; p <= 5; ++p) {
    Worst all;
    for (int curve = 0; curve < 20; ++curve) {
      const Worst w = compare(random_nurbs(rng, p), rng, 500);
      all = {std::max(all.point, w.point), std::max(all.d1, w.d1), std::max(all.d2, w.d2), std::max(all.d3, w.d3)};
    }
    std::cout << "degree " << p << ", 20 curves x 500 parameters: point " << all.point << ", d1 " << all.d1
              << ", d2 " << all.d2 << ", d3 " << all.d3 << "\n";
    expect_close(all, "degree " + std::to_string(p));
  }
}

}  // namespace
}  // namespace nurbsd::planner

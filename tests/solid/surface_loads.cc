// The nodal forces of the solid's surface loads (Solid::
// surface_load_nodal_forces()), against exact sums:
// 1. a uniform dead traction t on the face x = 1 of a block (distorted
//    interior mesh, Q1 and Q2): sum_a f_a = t |face|, also after a
//    deformation (a dead load is per reference area);
// 2. a uniform follower pressure on the whole (closed) boundary: sum_a f_a
//    = -p int n da = 0, undeformed and after a non-uniform deformation;
// 3. a follower pressure on the top face after x = R S X (rotation R,
//    stretch S): sum_a f_a = -p cof(S) e_y |face_0| rotated by R, the force
//    on the current face (a pressure on the reference face would give
//    -p |face_0| e_y);
// 4. at a converged static solution with a traction and a pressure, the
//    elastic nodal force equals the surface loads on every free component
//    (the loads are the f_ext of the solid's own residual).
#include <ifem/base/exceptions.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "solid_test_util.h"

using namespace dealii;

namespace
{
  template <int dim>
  std::string
  block_text(const unsigned int degree, const std::string &solid_entries)
  {
    std::ostringstream t;
    t << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
      << " set Grid arguments = "
      << (dim == 2 ? "3, 4 : 0, 0 : 1, 2" : "2, 3, 2 : 0, 0, 0 : 1, 2, 3")
      << " : true\nend\n"
      << "subsection Output\n set Write fields = false\nend\n"
      << "subsection Solid\n set Material = neo-Hookean\n"
      << " set Shear modulus = 1\n set Poisson ratio = 0.3\n"
      << " set Finite element degree = " << degree << "\n"
      << " set Mesh transformation = x + 0.1*sin(pi*x)*sin(pi*y/2); y"
      << (dim == 3 ? "; z" : "") << "\n"
      << solid_entries << "end\n";
    return t.str();
  }

  template <int dim>
  Tensor<1, dim>
  sum(const std::vector<Tensor<1, dim>> &f)
  {
    Tensor<1, dim> s;
    for (const auto &x : f)
      s += x;
    return s;
  }

  template <int dim>
  double
  max_norm(const std::vector<Tensor<1, dim>> &f)
  {
    double m = 0;
    for (const auto &x : f)
      m = std::max(m, x.norm());
    return m;
  }

  // u_a = phi(X_a) - X_a at the nodes
  template <int dim, typename Map>
  void
  deform(ifem::solid::Solid<dim> &solid, const Map &phi)
  {
    const auto                 &X = solid.reference_positions();
    std::vector<Tensor<1, dim>> u(X.size());
    for (unsigned int a = 0; a < X.size(); ++a)
      u[a] = phi(X[a]) - X[a];
    solid.set_displacement(solid.nodal_to_dof_vector(u));
  }

  template <int dim>
  Point<dim>
  wavy(const Point<dim> &X)
  {
    Point<dim> x = X;
    x[0] += 0.1 * std::sin(X[1]) * X[0];
    x[1] += 0.05 * std::cos(2 * X[0]) + 0.1 * X[0] * X[1];
    if (dim == 3)
      x[2] += 0.02 * X[0] * X[2];
    return x;
  }

  template <int dim>
  void
  test_traction(const unsigned int degree)
  {
    const std::string tag
      = std::to_string(dim) + "d Q" + std::to_string(degree) + " traction: ";
    ParameterHandler prm;
    auto             solid = make_solid<dim>(
      prm,
      block_text<dim>(degree,
                      dim == 2
                                    ? " set Traction boundaries = 1 : 0.3; -0.7\n"
                                    : " set Traction boundaries = 1 : 0.3; -0.7; 0.2\n"));
    ifem_tests::check(tag + "has surface loads", solid->has_surface_loads());
    Tensor<1, dim> t;
    t[0] = 0.3;
    t[1] = -0.7;
    if (dim == 3)
      t[dim - 1] = 0.2;
    const double area = dim == 2 ? 2. : 6.; // the face x = 1
    ifem_tests::check_close(
      tag + "|sum f - t A|",
      (sum(solid->surface_load_nodal_forces(0.)) - area * t).norm(),
      0.,
      1e-13);
    deform<dim>(*solid, wavy<dim>);
    ifem_tests::check_close(
      tag + "deformed: |sum f - t A_0|",
      (sum(solid->surface_load_nodal_forces(0.)) - area * t).norm(),
      0.,
      1e-13);
  }

  template <int dim>
  void
  test_pressure(const unsigned int degree)
  {
    const std::string tag
      = std::to_string(dim) + "d Q" + std::to_string(degree) + " pressure: ";
    const double p = 1.7;
    {
      std::string all = " set Pressure boundaries = 0 : 1.7";
      for (unsigned int id = 1; id < 2 * dim; ++id)
        all += " | " + std::to_string(id) + " : 1.7";
      ParameterHandler prm;
      auto solid   = make_solid<dim>(prm, block_text<dim>(degree, all + "\n"));
      const auto f = solid->surface_load_nodal_forces(0.);
      ifem_tests::check(tag + "closed surface has nodal forces",
                        max_norm(f) > 0.01);
      ifem_tests::check_close(tag + "closed surface: |sum f| / max |f|",
                              sum(f).norm() / max_norm(f),
                              0.,
                              1e-13);
      deform<dim>(*solid, wavy<dim>);
      const auto g = solid->surface_load_nodal_forces(0.);
      ifem_tests::check_close(tag + "closed surface, deformed: |sum f| / max",
                              sum(g).norm() / max_norm(g),
                              0.,
                              1e-13);
    }
    {
      ParameterHandler prm;
      auto             solid = make_solid<dim>(
        prm,
        block_text<dim>(degree, " set Pressure boundaries = 3 : 1.7\n"));
      // x = R S X: rotation by 0.4 about z, stretch (1.3, 0.8, 1.1)
      const double   c = std::cos(0.4), s = std::sin(0.4);
      const double   s1 = 1.3, s2 = 0.8, s3 = 1.1;
      Tensor<2, dim> R;
      R[0][0] = c;
      R[0][1] = -s;
      R[1][0] = s;
      R[1][1] = c;
      if (dim == 3)
        R[dim - 1][dim - 1] = 1;
      deform<dim>(*solid, [&](const Point<dim> &X) {
        Tensor<1, dim> y;
        y[0] = s1 * X[0];
        y[1] = s2 * X[1];
        if (dim == 3)
          y[dim - 1] = s3 * X[dim - 1];
        return Point<dim>(R * y);
      });
      // the top face y = 2: |face_0| = 1 (2d) or 1 * 3 (3d); cof(S) e_y =
      // s1 (s3) e_y
      Tensor<1, dim> e_y;
      e_y[1]                        = 1;
      const double         factor   = dim == 2 ? s1 * 1. : s1 * s3 * 3.;
      const Tensor<1, dim> expected = -p * factor * (R * e_y);
      ifem_tests::check_close(
        tag
          + "rotated, stretched top face: |sum f - "
            "(-p cof(F) N A_0)|",
        (sum(solid->surface_load_nodal_forces(0.)) - expected).norm(),
        0.,
        1e-13);
    }
  }

  template <int dim>
  void
  test_equilibrium()
  {
    const std::string tag = std::to_string(dim) + "d equilibrium: ";
    ParameterHandler  prm;
    auto              solid = make_solid<dim>(
      prm,
      block_text<dim>(
        dim == 2 ? 2 : 1,
        std::string(" set Dirichlet boundaries = 0 : 0; 0")
          + (dim == 3 ? "; 0" : "") + "\n set Traction boundaries = 1 : 0; 0.05"
          + (dim == 3 ? "; 0.02" : "")
          + "\n set Pressure boundaries = 3 : 0.04*(1+t)\n"
                         " subsection Time integration\n  set Load steps = 2\n end\n"
                         " subsection Solver\n  set Newton relative tolerance = 1e-11\n"
                         " end\n"));
    solid->solve_static();
    std::vector<Tensor<1, dim>> f_int;
    const double                jmin
      = solid->elastic_nodal_force(solid->displacement(), f_int);
    ifem_tests::check(tag + "min J > 0", jmin > 0);
    // the static loads are at t = 1
    const auto  f_ext   = solid->surface_load_nodal_forces(1.);
    const auto &clamped = solid->clamped_components();
    const auto &X       = solid->reference_positions();
    double      err = 0, scale = max_norm(f_ext), held = 0;
    bool        clamps_right = true;
    for (unsigned int a = 0; a < X.size(); ++a)
      for (unsigned int d = 0; d < dim; ++d)
        {
          clamps_right
            = clamps_right && (clamped[a][d] == (std::abs(X[a][0]) < 1e-12));
          if (clamped[a][d])
            held += std::abs(f_int[a][d] - f_ext[a][d]);
          else
            err = std::max(err, std::abs(f_int[a][d] - f_ext[a][d]));
        }
    ifem_tests::check(tag + "clamped components: the nodes at x = 0",
                      clamps_right && solid->has_clamped_components());
    ifem_tests::check(tag + "the support carries a reaction", held > 1e-3);
    ifem_tests::check_close(tag
                              + "free components: max |f_int - f_ext| / "
                                "max |f_ext|",
                            err / scale,
                            0.,
                            1e-8);
    // the same loads at another time differ (the pressure's t)
    ifem_tests::check(
      tag + "the pressure depends on time",
      max_norm(solid->surface_load_nodal_forces(2.)) > 0
        && (sum(solid->surface_load_nodal_forces(2.)) - sum(f_ext)).norm()
             > 1e-3);
    std::cout << tag << "max |f_int - f_ext| / max |f_ext| < 1e-8" << std::endl;
  }

  template <int dim>
  void
  test_no_loads()
  {
    ParameterHandler prm;
    auto             solid = make_solid<dim>(prm, block_text<dim>(1, ""));
    ifem_tests::check(std::to_string(dim) + "d: no surface loads",
                      !solid->has_surface_loads()
                        && max_norm(solid->surface_load_nodal_forces(0.)) == 0
                        && solid->surface_load_nodal_forces(0.).size()
                             == solid->n_nodes());
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const unsigned int degree : {1u, 2u})
    {
      test_traction<2>(degree);
      test_traction<3>(degree);
      test_pressure<2>(degree);
      test_pressure<3>(degree);
    }
  test_equilibrium<2>();
  test_equilibrium<3>();
  test_no_loads<2>();
  test_no_loads<3>();
  std::cout << "surface loads: sums and equilibrium checked" << std::endl;
  return ifem_tests::exit_code();
}

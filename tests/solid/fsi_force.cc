// The FSI interface of the solid (Eq. 13a), against hand computations:
// 1. rigid translation with a uniform acceleration a: sum_a f_inert_a =
//    (rho_s - rho_f) vol a (consistent mass, exact for any mesh);
// 2. zero fluid velocity: an unstressed solid (identity and a rigid
//    rotation) has f_int = 0 at every node; a stressed one has
//    sum_a f_int_a = 0 (sum_a Grad N_a = 0);
// 3. a uniform fluid velocity gradient L on a single unit cell stretched
//    by F = diag(2, 1) (2d) or diag(2, 1, 1) (3d): the P_f part of f_int at
//    the node X = 0 is -P_f int Grad N_0 (computed by hand below), with P_f = J
//    sigma_f F^-T, sigma_f = mu_f (L + L^T);
// 4. f_ext = (rho_s - rho_f) g N_a integrated + extra forces: the sum is
//    (rho_s - rho_f) vol g + sum extra;
// 5. set_nodal_velocities / advance_positions: x = X + dt v and the
//    acceleration (v - 0) / dt; positions identical on 1 and 2 ranks
//    (the test also runs under mpirun -np 2).
#include <ifem/base/exceptions.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "solid_test_util.h"

using namespace dealii;

template <int dim>
std::string
mesh_text(const std::string &repetitions, const std::string &extra = "")
{
  std::ostringstream t;
  t << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
    << " set Grid arguments = " << repetitions << " : "
    << (dim == 2 ? "0, 0 : 1, 1" : "0, 0, 0 : 1, 1, 1") << " : true\nend\n"
    << "subsection Solid\n set Material = neo-Hookean\n set Density = 3\n"
    << " set Shear modulus = 2\n set Poisson ratio = 0.3\n"
    << extra << "end\n";
  return t.str();
}

template <int dim>
void
test()
{
  const std::string tag   = std::to_string(dim) + "d: ";
  const double      rho_s = 3, rho_f = 1.2, mu_f = 0.7;
  {
    // a distorted mesh: the mass sums must not depend on the cell shapes
    ParameterHandler prm;
    auto             solid = make_solid<dim>(
      prm,
      mesh_text<dim>(dim == 2 ? "3, 4" : "2, 3, 2",
                     " set Mesh transformation = "
                       + std::string(dim == 2
                                       ? "x + 0.1*sin(pi*x)*sin(pi*y); y"
                                       : "x + 0.1*sin(pi*x)*sin(pi*y); y; z")
                       + "\n set Finite element degree = 2\n"));
    const unsigned int n = solid->n_nodes();
    Tensor<1, dim>     acc, g;
    for (unsigned int d = 0; d < dim; ++d)
      {
        acc[d] = 0.5 + d;
        g[d]   = -1. - 2. * d;
      }
    std::vector<Tensor<1, dim>> accelerations(n, acc), extra(n);
    for (unsigned int a = 0; a < n; ++a)
      extra[a][0] = 0.01 * a;
    const auto f = solid->fsi_force(rho_f, mu_f, g, accelerations, {}, extra);
    Tensor<1, dim> sum_inert, sum_int, sum_ext, sum_extra;
    double         max_int = 0;
    for (unsigned int a = 0; a < n; ++a)
      {
        sum_inert += f.inertial[a];
        sum_int += f.internal[a];
        sum_ext += f.external[a];
        sum_extra += extra[a];
        max_int = std::max(max_int, f.internal[a].norm());
        ifem_tests::check_close(
          tag + "total = -inert - int + ext",
          (f.total[a] + f.inertial[a] + f.internal[a] - f.external[a]).norm(),
          0.,
          1e-13);
      }
    const double vol = solid->reference_volume();
    ifem_tests::check_close(tag + "volume", vol, 1., 1e-12);
    ifem_tests::check_close(tag + "sum f_inert = (rho_s - rho_f) vol a",
                            (sum_inert - (rho_s - rho_f) * vol * acc).norm(),
                            0.,
                            1e-12);
    ifem_tests::check_close(
      tag + "sum f_ext = (rho_s - rho_f) vol g + extra",
      (sum_ext - (rho_s - rho_f) * vol * g - sum_extra).norm(),
      0.,
      1e-12);
    ifem_tests::check_close(tag + "unstressed: max |f_int|",
                            max_int,
                            0.,
                            1e-14);

    // a rigid rotation by 30 degrees about the origin (in the x-y plane)
    const double   c = std::cos(numbers::PI / 6), s = std::sin(numbers::PI / 6);
    Vector<double> u(solid->displacement().size());
    const auto    &X = solid->reference_positions();
    // the node ordering: set u through the velocity interface and advance
    // by dt = 1 from u = 0
    std::vector<Tensor<1, dim>> w(n);
    for (unsigned int a = 0; a < n; ++a)
      {
        w[a][0] = c * X[a][0] - s * X[a][1] - X[a][0];
        w[a][1] = s * X[a][0] + c * X[a][1] - X[a][1];
      }
    solid->set_nodal_velocities(w);
    solid->advance_positions(1.);
    const auto f_rot   = solid->fsi_force(rho_f, mu_f, g, accelerations, {});
    double     max_rot = 0;
    for (unsigned int a = 0; a < n; ++a)
      max_rot = std::max(max_rot, f_rot.internal[a].norm());
    // Q2 on a curved map is not exactly a rotation inside the cells for
    // the exact quadrature, but a rigid motion of the nodes is one of the
    // FE field: F = R at every point.
    ifem_tests::check_close(tag + "rigid rotation: max |f_int|",
                            max_rot,
                            0.,
                            1e-12);

    // a stressed state (no fluid): the internal forces are self-equilibrated
    for (unsigned int a = 0; a < n; ++a)
      for (unsigned int d = 0; d < dim; ++d)
        w[a][d] = 0.05 * std::sin(3 * X[a][0] + d) * X[a][1];
    solid->set_nodal_velocities(w);
    solid->advance_positions(1.);
    const auto     f_st = solid->fsi_force(rho_f, mu_f, g, accelerations, {});
    Tensor<1, dim> sum_st;
    double         max_st = 0;
    for (unsigned int a = 0; a < n; ++a)
      {
        sum_st += f_st.internal[a];
        max_st = std::max(max_st, f_st.internal[a].norm());
      }
    ifem_tests::check(tag + "stressed state has internal forces",
                      max_st > 1e-3);
    ifem_tests::check_close(tag + "stressed: |sum f_int| / max",
                            sum_st.norm() / max_st,
                            0.,
                            1e-12);

    // advance_positions: x = X + u, the acceleration (v - v_prev) / dt
    const auto x        = solid->current_positions();
    const auto acc_back = solid->nodal_accelerations();
    double     err = 0, err_a = 0;
    for (unsigned int a = 0; a < n; ++a)
      {
        Point<dim> expected = X[a];
        expected[0] += c * X[a][0] - s * X[a][1] - X[a][0];
        expected[1] += s * X[a][0] + c * X[a][1] - X[a][1];
        expected += w[a];
        err = std::max(err, (x[a] - expected).norm());
        // v went from the rotation field to w over dt = 1
        Tensor<1, dim> rot;
        rot[0] = c * X[a][0] - s * X[a][1] - X[a][0];
        rot[1] = s * X[a][0] + c * X[a][1] - X[a][1];
        err_a  = std::max(err_a, (acc_back[a] - (w[a] - rot)).norm());
      }
    ifem_tests::check_close(tag + "x = X + sum dt v", err, 0., 1e-14);
    ifem_tests::check_close(tag + "a = (v - v_prev) / dt", err_a, 0., 1e-14);
    std::cout << tag << n << " nodes; sums of f_inert, f_ext, f_int checked"
              << std::endl;
  }

  {
    // one unit cell, Q1, stretched by F = diag(2, 1[, 1]): u = (x, 0[, 0])
    ParameterHandler prm;
    auto             solid
      = make_solid<dim>(prm, mesh_text<dim>(dim == 2 ? "1, 1" : "1, 1, 1"));
    const unsigned int          n = solid->n_nodes();
    const auto                 &X = solid->reference_positions();
    std::vector<Tensor<1, dim>> w(n), zero(n);
    for (unsigned int a = 0; a < n; ++a)
      w[a][0] = X[a][0];
    solid->set_nodal_velocities(w);
    solid->advance_positions(1.);
    Tensor<2, dim> L;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        L[i][j] = 0.3 * (i + 1) - 0.2 * j * j + (i == j ? 0.1 : 0.);
    const auto with = solid->fsi_force(rho_f,
                                       mu_f,
                                       Tensor<1, dim>(),
                                       zero,
                                       [&](const unsigned int,
                                           const unsigned int,
                                           const Point<dim> &) { return L; });
    const auto without
      = solid->fsi_force(rho_f, mu_f, Tensor<1, dim>(), zero, {});
    // by hand: J = 2, F^-T = diag(1/2, 1, 1), sigma = mu_f (L + L^T),
    // P_f = J sigma F^-T: column 0 of sigma times 1, the others times 2.
    // int_cell Grad N_0 dX for the node at the origin: -1/2^(dim-1) in
    // every direction. f_int part of P_f: -P_f int Grad N_0.
    double sigma[3][3], Pf[3][3];
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        sigma[i][j] = mu_f * (L[i][j] + L[j][i]);
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        Pf[i][j] = 2. * sigma[i][j] * (j == 0 ? 0.5 : 1.);
    const double gradN  = -1. / (dim == 2 ? 2. : 4.);
    unsigned int origin = numbers::invalid_unsigned_int;
    for (unsigned int a = 0; a < n; ++a)
      if (X[a].norm() < 1e-14)
        origin = a;
    ifem_tests::check(tag + "node at the origin", origin < n);
    for (unsigned int i = 0; i < dim; ++i)
      {
        double expected = 0;
        for (unsigned int j = 0; j < dim; ++j)
          expected -= Pf[i][j] * gradN; // -int P_f : Grad N_0
        ifem_tests::check_close(
          tag + "P_f part of f_int at the origin, component "
            + std::to_string(i),
          with.internal[origin][i] - without.internal[origin][i],
          expected,
          1e-13);
      }
    // the stretched solid itself is stressed: f_int != 0 without the fluid
    ifem_tests::check(tag + "stretched cell has internal forces",
                      without.internal[origin].norm() > 0.1);
    std::cout << tag << "P_f of a uniform velocity gradient matches by hand"
              << std::endl;

    // an inverted state (x -> -x): SolverFailure naming the cell, on all
    // ranks (no rank may hang in the reduction)
    for (unsigned int a = 0; a < n; ++a)
      w[a][0] = -3. * X[a][0]; // u_x = X_x - 3 X_x: F_xx = -1
    solid->set_nodal_velocities(w);
    solid->advance_positions(1.);
    bool thrown = false;
    try
      {
        solid->fsi_force(rho_f, mu_f, Tensor<1, dim>(), zero, {});
      }
    catch (const ifem::SolverFailure &e)
      {
        thrown
          = std::string(e.what()).find("inverted element") != std::string::npos
            && std::string(e.what()).find("in cell") != std::string::npos;
      }
    ifem_tests::check(tag + "inverted state: SolverFailure naming the cell",
                      thrown);
  }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>();
  test<3>();
  return ifem_tests::exit_code();
}

// The volume penalty (`Interactions/volume`) on hollow solids against exact
// values:
// (a) the nodal forces equal -dPhi_h/dx_a by central differences of the
//     energy over every displacement DoF (h = 1e-6), to 1e-6 relative to
//     max |f_a|, on a randomly displaced hollow disc (Q2) and hollow sphere
//     (Q1), for the cavity (id 0) and the outer surface (id 1), and they
//     sum to zero force and torque;
// (b) after a uniform stretch x = s X, Phi_h = k V0 (s^dim - 1)^2 / 2 and
//     the force on each surface node of the cavity is the pressure
//     k (1 - s^dim) on it: sum_a f_a . x_a = dim k (1 - s^dim) s^dim V0;
// (c) bad input: an unset or negative stiffness, an unknown solid, and a
//     solid without Solid/Enclosed volume boundaries name the entry.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/physics/volume_constraint.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "../tests.h"
#include "prm_text.h"

using namespace dealii;
using namespace ifem;

namespace
{
  template <int dim>
  std::unique_ptr<solid::Solid<dim>>
  make_shell(const unsigned int degree, const std::string &ids = "0")
  {
    std::ostringstream t;
    t << "subsection Mesh\n set Grid generator = hyper_shell\n"
      << " set Grid arguments = "
      << (dim == 2 ? "0.2, 0.1 : 1 : 1.3 : 8 : true"
                   : "0.2, 0.1, -0.3 : 1 : 1.3 : 6 : true")
      << "\n set Global refinements = 1\nend\n"
      << "subsection Solid\n set Finite element degree = " << degree
      << "\n set Enclosed volume boundaries = " << ids << "\nend\n";
    return physics_tests::solid_from_text<dim>(t.str(), MPI_COMM_SELF);
  }

  template <int dim>
  std::unique_ptr<physics::InteractionTerm<dim>>
  make_term(const std::string &entries)
  {
    return physics_tests::term_from_text<dim>("volume", entries, {"A"});
  }

  template <int dim>
  double
  evaluate(const physics::InteractionTerm<dim>      &term,
           const solid::Solid<dim>                  &solid,
           std::vector<std::vector<Tensor<1, dim>>> &forces)
  {
    const auto                           surface = solid.surface_quadrature();
    const auto                           x       = solid.current_positions();
    const std::vector<Tensor<1, dim>>    v(solid.n_nodes());
    std::vector<physics::SolidView<dim>> views = {{"A", x, v, surface, &solid}};
    forces.assign(1, std::vector<Tensor<1, dim>>(solid.n_nodes()));
    return term.add_nodal_forces(views, 0., forces);
  }

  template <int dim>
  void
  test_derivative(const unsigned int degree, const std::string &id)
  {
    const std::string what
      = std::to_string(dim) + "d Q" + std::to_string(degree) + ", id " + id;
    auto         solid = make_shell<dim>(degree, id);
    const auto   term  = make_term<dim>("set Stiffness = 250");
    std::mt19937 random(3);
    std::uniform_real_distribution<double> r(-0.05, 0.05);
    Vector<double>                         u0(solid->displacement().size());
    for (auto &x : u0)
      x = r(random);
    solid->set_displacement(u0);

    std::vector<std::vector<Tensor<1, dim>>> f, scratch;
    const double   energy = evaluate(*term, *solid, f);
    double         f_max = 0, error = 0;
    Tensor<1, dim> F;
    double         torque_xy = 0;
    const auto     x         = solid->current_positions();
    for (unsigned int a = 0; a < f[0].size(); ++a)
      {
        f_max = std::max(f_max, f[0][a].norm());
        F += f[0][a];
        torque_xy += x[a][0] * f[0][a][1] - x[a][1] * f[0][a][0];
      }
    const double h = 1e-6;
    for (unsigned int a = 0; a < solid->n_nodes(); ++a)
      for (unsigned int c = 0; c < dim; ++c)
        {
          Vector<double> w = u0;
          w[solid->node_dof_indices()[a][c]] += h;
          solid->set_displacement(w);
          const double e_plus = evaluate(*term, *solid, scratch);
          w[solid->node_dof_indices()[a][c]] -= 2 * h;
          solid->set_displacement(w);
          const double e_minus = evaluate(*term, *solid, scratch);
          error
            = std::max(error,
                       std::abs(-(e_plus - e_minus) / (2 * h) - f[0][a][c]));
        }
    std::cout << what << ": Phi_h = " << energy << ", max |f_a| = " << f_max
              << ", max |f - (-dPhi/dx)_fd| / max |f_a| = " << error / f_max
              << ", |sum f_a| = " << F.norm() << ", torque " << torque_xy
              << std::endl;
    ifem_tests::check(what + ": a displaced shell has forces", f_max > 1e-3);
    ifem_tests::check_close(what + ": f = -dPhi_h/dx_a (central differences)",
                            error / f_max,
                            0.,
                            1e-6);
    ifem_tests::check_close(what + ": zero net force",
                            F.norm() / f_max,
                            0.,
                            1e-12);
    ifem_tests::check_close(what + ": zero net torque (xy)",
                            torque_xy / f_max,
                            0.,
                            1e-12);
  }

  template <int dim>
  void
  test_stretch()
  {
    const std::string           tag   = std::to_string(dim) + "d stretch: ";
    auto                        solid = make_shell<dim>(1);
    const double                k = 40., s = 0.97, sd = std::pow(s, dim);
    const double                V0   = solid->enclosed_volume(false);
    const auto                  term = make_term<dim>("set Stiffness = 40");
    const auto                  X    = solid->reference_positions();
    std::vector<Tensor<1, dim>> u(X.size());
    for (unsigned int a = 0; a < X.size(); ++a)
      u[a] = (s - 1) * X[a];
    solid->set_displacement(solid->nodal_to_dof_vector(u));
    std::vector<std::vector<Tensor<1, dim>>> f;
    const double energy = evaluate(*term, *solid, f);
    ifem_tests::check_close(tag + "Phi_h = k V0 (s^dim - 1)^2 / 2",
                            energy,
                            k * V0 * (sd - 1) * (sd - 1) / 2,
                            1e-12 * energy);
    // sum_a f_a . x_a = -p int x . n_cavity da = ... with p = k (1 - s^d):
    // f_a = p int N_a n_cavity da, sum_a x_a N_a = x, int x . n da = dim V
    double     virial = 0;
    const auto x      = solid->current_positions();
    for (unsigned int a = 0; a < x.size(); ++a)
      virial += f[0][a] * x[a];
    const double expected = dim * k * (1 - sd) * sd * V0;
    ifem_tests::check_close(tag + "sum f_a . x_a = dim p V",
                            virial,
                            expected,
                            1e-12 * std::abs(expected));
  }

  template <int dim>
  void
  expect_refusal(const std::function<void()> &make, const std::string &message)
  {
    bool right = false;
    try
      {
        make();
      }
    catch (const InputError &e)
      {
        right = std::string(e.what()).find(message) != std::string::npos;
        std::cout << "  refused: " << e.what() << std::endl;
      }
    ifem_tests::check("refused with '" + message + "'", right);
  }

  void
  test_refusals()
  {
    const std::string entry = "Interactions/volume/";
    expect_refusal<2>([] { make_term<2>(""); }, entry + "Stiffness = '': must");
    expect_refusal<2>([] { make_term<2>("set Stiffness = -1"); },
                      entry + "Stiffness = -1: must be positive");
    expect_refusal<2>([] { make_term<2>("set Stiffness = 1\nset Solids = B"); },
                      entry + "Solids");
    expect_refusal<2>(
      [] {
        auto solid = make_shell<2>(1, "");
        auto term  = make_term<2>("set Stiffness = 1");
        std::vector<std::vector<Tensor<1, 2>>> f;
        evaluate(*term, *solid, f);
      },
      entry + "Solids: 'A' has no Solid/Enclosed volume boundaries");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string id : {"0", "1"})
    {
      test_derivative<2>(2, id);
      test_derivative<3>(1, id);
    }
  test_stretch<2>();
  test_stretch<3>();
  test_refusals();
  return ifem_tests::exit_code();
}

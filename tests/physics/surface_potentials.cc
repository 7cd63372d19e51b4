// The surface pair potentials (morse, lennard-jones, spring) between the
// surface quadrature points of solids, created through `Interactions`:
// (a) the nodal forces equal -dPhi_h/dx_a by central differences of the
//     energy over every displacement DoF (h = 1e-5), to 1e-6 relative to
//     max |f_a|: two curved, randomly displaced Q2 blocks in 2d (pairs
//     A:B, and A:A for morse and spring), two Q1 cubes in 3d (morse);
// (b) the forces and torques of both solids sum to zero, to 1e-12
//     relative to sum |f_a| and sum |x_a| |f_a| (with a cut-off that
//     leaves pairs out);
// (c) two long flat blocks at gap g (2d): the force per reference area on
//     the nodes of the middle of A's top equals the 1d integral
//     t_y = g int phi'(r) / r ds, r = sqrt(s^2 + g^2), |s| < sqrt(rc^2 -
//     g^2), of the other surface, to 1e-6 relative (t_x to 1e-6 of t_y);
//     in 3d (lennard-jones), a small block under a wide plate: the plane
//     integral t_z = g int phi'(r) / r 2 pi rho d rho, to 1e-6;
// (d) bad input: an unknown term name, an entry of a term not listed, a
//     cut-off below r0, a negative strength, a pair naming a missing solid
//     are InputErrors naming the entry.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/physics/surface_potentials.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "../tests.h"

using namespace dealii;
using namespace ifem;

namespace
{
  template <int dim>
  std::unique_ptr<solid::Solid<dim>>
  make_block(const std::string &arguments,
             const unsigned int degree,
             const std::string &transformation = "")
  {
    std::ostringstream t;
    t << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
      << " set Grid arguments = " << arguments << "\nend\n"
      << "subsection Solid\n set Finite element degree = " << degree << "\n";
    if (!transformation.empty())
      t << " set Mesh transformation = " << transformation << "\n";
    t << "end\n";
    ParameterHandler prm;
    solid::Solid<dim>::declare_parameters(prm);
    ifem::parse_parameters(prm, t.str(), "test", {});
    solid::SolidParameters<dim> p;
    p.parse_parameters(prm);
    return std::make_unique<solid::Solid<dim>>(p);
  }

  template <int dim>
  std::unique_ptr<physics::InteractionTerm<dim>>
  make_term(const std::string &term, const std::string &entries)
  {
    const std::string text = "subsection Interactions\n set Terms = " + term
                             + "\n subsection " + term + "\n" + entries
                             + "\n end\nend\n";
    ParameterHandler prm;
    physics::InteractionParameters::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "test", {});
    physics::InteractionParameters p;
    p.parse_parameters(prm);
    auto terms = p.create_terms<dim>(prm, {"A", "B"});
    return std::move(terms.front());
  }

  const std::vector<std::string> names = {"A", "B"};

  /** Phi_h and the nodal forces of @p term on @p solids. */
  template <int dim>
  double
  evaluate(const physics::InteractionTerm<dim>      &term,
           const std::vector<solid::Solid<dim> *>   &solids,
           std::vector<std::vector<Tensor<1, dim>>> &forces)
  {
    std::vector<solid::SurfaceQuadrature<dim>> surfaces;
    std::vector<std::vector<Point<dim>>>       x;
    std::vector<std::vector<Tensor<1, dim>>>   v;
    for (const auto *s : solids)
      {
        surfaces.push_back(s->surface_quadrature());
        x.push_back(s->current_positions());
        v.emplace_back(s->n_nodes());
      }
    std::vector<physics::SolidView<dim>> views;
    forces.clear();
    for (unsigned int i = 0; i < solids.size(); ++i)
      {
        views.push_back({names[i], x[i], v[i], surfaces[i]});
        forces.emplace_back(solids[i]->n_nodes());
      }
    return term.add_nodal_forces(views, 0., forces);
  }

  template <int dim>
  void
  displace(solid::Solid<dim>    &s,
           const Tensor<1, dim> &shift,
           const double          a,
           std::mt19937         &random)
  {
    std::uniform_real_distribution<double> u(-a, a);
    Vector<double>                         d(s.displacement().size());
    for (const auto &dofs : s.node_dof_indices())
      for (unsigned int c = 0; c < dim; ++c)
        d[dofs[c]] = shift[c] + u(random);
    s.set_displacement(d);
  }

  /** (a) and (b) for one term on two solids. */
  template <int dim>
  void
  test_derivative_and_balance(const std::string                      &term,
                              const std::string                      &entries,
                              const std::vector<solid::Solid<dim> *> &solids)
  {
    const auto                               t = make_term<dim>(term, entries);
    std::vector<std::vector<Tensor<1, dim>>> f, scratch;
    const double                             energy = evaluate(*t, solids, f);
    double                                   f_max = 0, error = 0;
    for (const auto &fs : f)
      for (const auto &fa : fs)
        f_max = std::max(f_max, fa.norm());
    const double h = 1e-5;
    for (unsigned int i = 0; i < solids.size(); ++i)
      {
        const Vector<double> u0 = solids[i]->displacement();
        for (unsigned int a = 0; a < solids[i]->n_nodes(); ++a)
          for (unsigned int c = 0; c < dim; ++c)
            {
              Vector<double> u = u0;
              u[solids[i]->node_dof_indices()[a][c]] += h;
              solids[i]->set_displacement(u);
              const double e_plus = evaluate(*t, solids, scratch);
              u[solids[i]->node_dof_indices()[a][c]] -= 2 * h;
              solids[i]->set_displacement(u);
              const double e_minus = evaluate(*t, solids, scratch);
              const double fd      = -(e_plus - e_minus) / (2 * h);
              error                = std::max(error, std::abs(fd - f[i][a][c]));
            }
        solids[i]->set_displacement(u0);
      }
    std::cout << dim << "d " << term << ": Phi_h = " << energy
              << ", max |f_a| = " << f_max
              << ", max |f - (-dPhi/dx)_fd| / max |f_a| = " << error / f_max
              << std::endl;
    ifem_tests::check(dim == 2 ? "2d forces are not zero" : "3d forces",
                      f_max > 0);
    ifem_tests::check_close(std::to_string(dim) + "d " + term
                              + ": f = -dPhi_h/dx_a (central differences)",
                            error / f_max,
                            0.,
                            1e-6);

    // (b) with a cut-off radius that leaves some pairs out
    Tensor<1, dim> total;
    double         torque = 0, f_sum = 0, m_sum = 0;
    Tensor<1, 3>   torque_3d;
    for (unsigned int i = 0; i < solids.size(); ++i)
      {
        const auto x = solids[i]->current_positions();
        for (unsigned int a = 0; a < x.size(); ++a)
          {
            total += f[i][a];
            f_sum += f[i][a].norm();
            m_sum += x[a].norm() * f[i][a].norm();
            if constexpr (dim == 2)
              torque += x[a][0] * f[i][a][1] - x[a][1] * f[i][a][0];
            else
              torque_3d += cross_product_3d(Tensor<1, 3>(x[a]), f[i][a]);
          }
      }
    if constexpr (dim == 3)
      torque = torque_3d.norm();
    std::cout << "  |sum f_a| / sum |f_a| = " << total.norm() / f_sum
              << ", |sum x_a x f_a| / sum |x_a||f_a| = "
              << std::abs(torque) / m_sum << std::endl;
    ifem_tests::check_close(term + ": total force",
                            total.norm() / f_sum,
                            0.,
                            1e-12);
    ifem_tests::check_close(term + ": total torque",
                            std::abs(torque) / m_sum,
                            0.,
                            1e-12);
  }

  void
  test_2d()
  {
    std::mt19937 random(7);
    auto         A = make_block<2>("4, 2 : 0, 0 : 1, 0.5 : false",
                           2,
                           "x + 0.05*sin(pi*y); y + 0.03*sin(pi*x)");
    auto         B = make_block<2>("3, 2 : 0, 0 : 1, 0.5 : false", 2);
    displace(*A, Tensor<1, 2>(), 0.01, random);
    displace(*B, Tensor<1, 2>({0.2, 0.8}), 0.01, random);
    const std::vector<solid::Solid<2> *> solids = {A.get(), B.get()};
    for (const std::string rc : {"2", "0.6"})
      {
        std::cout << "cut-off radius " << rc << std::endl;
        test_derivative_and_balance<2>(
          "morse",
          " set Pairs = A:B, A:A\n set Surface energy = 1\n set Zero force "
          "length = 0.3\n set Scaling factor = 4\n set Cut-off radius = "
            + rc,
          solids);
        test_derivative_and_balance<2>(
          "lennard-jones",
          " set Pairs = A:B\n set Well depth = 0.001\n set Length = 0.25\n"
          " set Cut-off radius = "
            + rc,
          solids);
        test_derivative_and_balance<2>(
          "spring",
          " set Pairs = all\n set Stiffness = 1\n set Rest length = 0.3\n"
          " set Cut-off radius = "
            + rc,
          solids);
      }
    test_derivative_and_balance<2>(
      "spring",
      " set Pairs = B:A, A:A\n set Stiffness = 1\n set Rest length = 0.3\n"
      " set Cut-off radius = 2",
      solids);
  }

  void
  test_3d()
  {
    std::mt19937 random(3);
    auto         A = make_block<3>("2, 2, 2 : 0, 0, 0 : 1, 1, 1 : false", 1);
    auto         B = make_block<3>("2, 2, 1 : 0, 0, 0 : 1, 1, 0.5 : false", 1);
    displace(*A, Tensor<1, 3>(), 0.01, random);
    displace(*B, Tensor<1, 3>({0.2, 0.1, 1.3}), 0.01, random);
    test_derivative_and_balance<3>(
      "morse",
      " set Pairs = A:B\n set Surface energy = 1\n set Zero force "
      "length = 0.3\n set Scaling factor = 4\n set Cut-off radius = 1",
      {A.get(), B.get()});
  }

  /**
   * (c) in 3d: a small block A (its top 0.3 x 0.3 at z = 0) under a wide
   * plate B (its bottom at z = g, reaching r_c beyond A): on the nodes
   * inside A's top the force per reference area equals the plane integral
   * t_z = g int_0^{rho_c} phi'(r) / r 2 pi rho d rho, r = sqrt(rho^2 +
   * g^2), of B's surface.
   */
  void
  test_flat_3d(const std::string                   &term,
               const std::string                   &entries,
               const std::function<double(double)> &dphi,
               const double                         g,
               const double                         rc)
  {
    auto A = make_block<3>("6, 6, 1 : -0.15, -0.15, -1.3 : 0.15, 0.15, 0 : "
                           "false",
                           2);
    auto B = make_block<3>("56, 56, 1 : -1.4, -1.4, 0 : 1.4, 1.4, 1.3 : "
                           "false",
                           2);
    Vector<double> d(B->displacement().size());
    for (const auto &dofs : B->node_dof_indices())
      d[dofs[2]] = g;
    B->set_displacement(d);
    const auto                             t = make_term<3>(term, entries);
    std::vector<std::vector<Tensor<1, 3>>> f;
    evaluate<3>(*t, {A.get(), B.get()}, f);

    const auto          surface = A->surface_quadrature();
    std::vector<double> area(A->n_nodes(), 0.);
    for (unsigned int p = 0; p < surface.size(); ++p)
      if (std::abs(surface.points[p][2]) < 1e-12)
        {
          const auto &nodes = surface.face_nodes[surface.point_face[p]];
          for (unsigned int k = 0; k < nodes.size(); ++k)
            area[nodes[k]] += surface.shape_values[p][k] * surface.weights[p];
        }
    const double       rho_c = std::sqrt(rc * rc - g * g);
    const QGauss<1>    gauss(10);
    double             exact = 0;
    const unsigned int n     = 4000;
    for (unsigned int k = 0; k < n; ++k)
      for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          const double rho = rho_c * (k + gauss.point(q)[0]) / n;
          const double r   = std::sqrt(rho * rho + g * g);
          exact
            += g * dphi(r) / r * 2. * M_PI * rho * gauss.weight(q) * rho_c / n;
        }
    double       err_z = 0, max_xy = 0;
    unsigned int n_nodes = 0;
    const auto  &X       = A->reference_positions();
    for (unsigned int a = 0; a < X.size(); ++a)
      if (std::abs(X[a][2]) < 1e-12 && std::abs(X[a][0]) < 0.15 - 1e-9
          && std::abs(X[a][1]) < 0.15 - 1e-9)
        {
          ++n_nodes;
          err_z = std::max(err_z, std::abs(f[0][a][2] / area[a] - exact));
          max_xy
            = std::max(max_xy, std::hypot(f[0][a][0], f[0][a][1]) / area[a]);
        }
    std::cout << "flat 3d " << term << " (g = " << g << ", rc = " << rc
              << "): t_z exact = " << exact << ", max rel. error over "
              << n_nodes << " nodes = " << err_z / std::abs(exact)
              << ", max |t_xy| / |t_z| = " << max_xy / std::abs(exact)
              << std::endl;
    ifem_tests::check("flat 3d: nodes inside the top", n_nodes == 121);
    ifem_tests::check_close("flat 3d " + term
                              + ": t_z against the plane integral",
                            err_z / std::abs(exact),
                            0.,
                            1e-6);
    ifem_tests::check_close("flat 3d " + term + ": t_x, t_y",
                            max_xy / std::abs(exact),
                            0.,
                            1e-6);
  }

  /** (c) for one potential with phi'(r) @p dphi. */
  void
  test_flat(const std::string                   &term,
            const std::string                   &entries,
            const std::function<double(double)> &dphi,
            const double                         g,
            const double                         rc)
  {
    const double   L = 6;
    auto           A = make_block<2>("120, 1 : 0, -3 : 6, 0 : false", 2);
    auto           B = make_block<2>("120, 1 : 0, 0 : 6, 3 : false", 2);
    Vector<double> d(B->displacement().size());
    for (const auto &dofs : B->node_dof_indices())
      d[dofs[1]] = g;
    B->set_displacement(d);
    const auto                             t = make_term<2>(term, entries);
    std::vector<std::vector<Tensor<1, 2>>> f;
    evaluate<2>(*t, {A.get(), B.get()}, f);

    // int N_a dGamma_0 over A's top
    const auto          surface = A->surface_quadrature();
    std::vector<double> area(A->n_nodes(), 0.);
    for (unsigned int p = 0; p < surface.size(); ++p)
      if (std::abs(surface.points[p][1]) < 1e-12)
        {
          const auto &nodes = surface.face_nodes[surface.point_face[p]];
          for (unsigned int k = 0; k < nodes.size(); ++k)
            area[nodes[k]] += surface.shape_values[p][k] * surface.weights[p];
        }
    // the closed form, by Gauss on many intervals
    const double       s_c = std::sqrt(rc * rc - g * g);
    const QGauss<1>    gauss(10);
    double             exact = 0;
    const unsigned int n     = 4000;
    for (unsigned int k = 0; k < n; ++k)
      for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          const double s = -s_c + 2 * s_c * (k + gauss.point(q)[0]) / n;
          const double r = std::sqrt(s * s + g * g);
          exact += g * dphi(r) / r * gauss.weight(q) * 2 * s_c / n;
        }
    double       err_y = 0, max_x = 0;
    unsigned int n_nodes = 0;
    const auto  &X       = A->reference_positions();
    for (unsigned int a = 0; a < X.size(); ++a)
      if (std::abs(X[a][1]) < 1e-12 && std::abs(X[a][0] - L / 2) <= 0.5)
        {
          ++n_nodes;
          err_y = std::max(err_y, std::abs(f[0][a][1] / area[a] - exact));
          max_x = std::max(max_x, std::abs(f[0][a][0] / area[a]));
        }
    std::cout << "flat " << term << " (g = " << g << ", rc = " << rc
              << "): t_y exact = " << exact << ", max rel. error over "
              << n_nodes << " nodes = " << err_y / std::abs(exact)
              << ", max |t_x| / |t_y| = " << max_x / std::abs(exact)
              << std::endl;
    ifem_tests::check("flat: nodes in the middle", n_nodes == 41);
    ifem_tests::check_close("flat " + term + ": t_y against the 1d integral",
                            err_y / std::abs(exact),
                            0.,
                            1e-6);
    ifem_tests::check_close("flat " + term + ": t_x",
                            max_x / std::abs(exact),
                            0.,
                            1e-6);
  }

  bool
  refused(const std::string &text, const std::string &entry)
  {
    try
      {
        ParameterHandler prm;
        physics::InteractionParameters::declare_parameters(prm, text);
        ifem::parse_parameters(prm, text, "test", {});
        physics::InteractionParameters p;
        p.parse_parameters(prm);
        p.create_terms<2>(prm, {"A", "B"});
      }
    catch (const InputError &e)
      {
        const std::string what = e.what();
        std::cout << "refused: " << what << std::endl;
        return what.find(entry) != std::string::npos;
      }
    return false;
  }

  void
  test_bad_input()
  {
    const auto morse = [](const std::string &entries) {
      return "subsection Interactions\n set Terms = morse\n subsection "
             "morse\n set Surface energy = 1\n set Zero force length = "
             "0.3\n set Cut-off radius = 1\n"
             + entries + "\n end\nend\n";
    };
    ifem_tests::check("a valid term is accepted", !refused(morse(""), ""));
    ifem_tests::check(
      "unknown term name",
      refused("subsection Interactions\n set Terms = morse, moorse\nend\n",
              "Interactions/Terms: 'moorse' is not a known force term "
              "(known: ")
        && refused("subsection Interactions\n set Terms = moorse\nend\n",
                   "lennard-jones, morse, spring"));
    ifem_tests::check("an entry of a term not listed",
                      refused(morse("end\nsubsection spring\n set "
                                    "Stiffness = 1"),
                              "Interactions.spring"));
    ifem_tests::check("a term named twice",
                      refused("subsection Interactions\n set Terms = morse, "
                              "morse\nend\n",
                              "Interactions/Terms"));
    ifem_tests::check("cut-off below r0",
                      refused(morse(" set Cut-off radius = 0.2"),
                              "Interactions/morse/Cut-off radius"));
    ifem_tests::check("negative strength",
                      refused(morse(" set Surface energy = -1"),
                              "Interactions/morse/Surface energy"));
    ifem_tests::check(
      "LJ cut-off below sigma",
      refused("subsection Interactions\n set Terms = lennard-jones\n "
              "subsection lennard-jones\n set Well depth = 1\n set Length = "
              "1\n set Cut-off radius = 0.5\n end\nend\n",
              "Interactions/lennard-jones/Cut-off radius"));
    ifem_tests::check(
      "negative spring",
      refused("subsection Interactions\n set Terms = spring\n subsection "
              "spring\n set Stiffness = -1\n set Cut-off radius = 1\n "
              "end\nend\n",
              "Interactions/spring/Stiffness"));
    ifem_tests::check("a pair naming a missing solid",
                      refused(morse(" set Pairs = A:C"),
                              "Interactions/morse/Pairs: 'C'"));
    ifem_tests::check("a pair that is not A:B",
                      refused(morse(" set Pairs = A"),
                              "Interactions/morse/Pairs"));
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test_bad_input();
  test_2d();
  test_3d();
  const double g = 0.3, rc = 2.2;
  test_flat(
    "morse",
    " set Pairs = A:B\n set Surface energy = 1\n set Zero force length = "
    "0.2\n set Scaling factor = 10\n set Cut-off radius = 2.2",
    [](const double r) {
      const double e = std::exp(10. * (0.2 - r));
      return -2. * 10. * (e * e - e);
    },
    g,
    rc);
  test_flat(
    "lennard-jones",
    " set Pairs = A:B\n set Well depth = 1\n set Length = 0.2\n set "
    "Cut-off radius = 2.2",
    [](const double r) {
      const double s6 = std::pow(0.2 / r, 6);
      return -24. * (2. * s6 * s6 - s6) / r;
    },
    g,
    rc);
  test_flat_3d(
    "lennard-jones",
    " set Pairs = A:B\n set Well depth = 1\n set Length = 0.2\n set "
    "Cut-off radius = 1.2",
    [](const double r) {
      const double s6 = std::pow(0.2 / r, 6);
      return -24. * (2. * s6 * s6 - s6) / r;
    },
    g,
    1.2);
  return ifem_tests::exit_code();
}

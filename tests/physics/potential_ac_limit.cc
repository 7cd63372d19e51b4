// The AC potential in a two-layer slab [0, 1]^2: x < 1/2 has (sigma_1,
// eps_1) = (1, eps), x > 1/2 (3, 4 eps) (ElectricField::set_medium), the
// electrodes x = 0 at V = e^{j 30 deg} and x = 1 at 0, the walls y = 0, 1
// insulating. The phasor potential is piecewise linear in x (Q1 is exact on
// a mesh with the interface on cell faces) with the interface value
//   phi_i = V y_1 / (y_1 + y_2),  y_k = sigma_k + j omega eps_k.
// (a) AC against this closed form at points, to 1e-8 V (GMRES + AMG and the
//     direct solver), for omega eps / sigma_1 = 1e-2, 1, 100;
// (b) the limit omega eps -> 0 (sigma fixed): the AC solve minus the DC
//     solve (V e^{j 30 deg} times the DC solution for 1 V) at the interface
//     is bounded by the first-order term
//       |phi_i - phi_i,DC| <= |V| omega |eps_1 sigma_2 - sigma_1 eps_2| /
//                             (sigma_1 + sigma_2)^2,
//     and reaches at least half of it (so it does depend on eps), for
//     omega eps / sigma_1 = 1e-2, 1e-4, 1e-6.
#include <ifem/physics/electric_field.h>

#include <deal.II/base/conditional_ostream.h>

#include <deal.II/fe/mapping_q.h>

#include <complex>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::physics;

const double               sigma_1 = 1., sigma_2 = 3., frequency = 1e3;
const double               omega = 2. * M_PI * frequency, phase = 30.;
const std::complex<double> V = std::polar(1., phase *M_PI / 180.);

std::complex<double>
exact_phi(const double x, const double eps)
{
  const std::complex<double> y1(sigma_1, omega * eps),
    y2(sigma_2, omega * 4. * eps);
  const std::complex<double> phi_i = V * y1 / (y1 + y2);
  return x < 0.5 ? V + (phi_i - V) * (x / 0.5) : phi_i * ((1. - x) / 0.5);
}

std::vector<FieldValue<2>>
solve(const parallel::distributed::Triangulation<2> &tria,
      const std::string                             &mode,
      const double                                   eps,
      const std::string                             &solver,
      const std::vector<Point<2>>                   &points,
      unsigned int                                  &iterations)
{
  const MappingQ<2>  mapping(1);
  std::ostringstream entries;
  entries << std::setprecision(17) << "set Mode = " << mode
          << "\nset Frequency = " << frequency
          << "\nset Conductivity = " << sigma_1
          << "\nset Permittivity = " << eps
          << "\nset Electrodes = 0 : " << (mode == "ac" ? "1 : 30" : "1")
          << ", 1 : 0"
          << "\nset Linear solver = " << solver << "\nset Tolerance = 1e-13";
  ElectricField<2> field(tria,
                         mapping,
                         physics_tests::field_parameters(entries.str()));
  field.set_medium(
    [eps](const typename Triangulation<2>::active_cell_iterator &cell) {
      return cell->center()[0] < 0.5 ? Medium{sigma_1, eps}
                                     : Medium{sigma_2, 4. * eps};
    });
  field.solve();
  iterations = field.last_iterations();
  return field.evaluate(points);
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ConditionalOStream               out(std::cout, physics_tests::is_root());
  try
    {
      const auto tria
        = physics_tests::make_mesh<2>("subdivided_hyper_rectangle",
                                      "4, 2 : 0, 0 : 1, 1 : true",
                                      2);
      std::vector<Point<2>> points;
      for (const double x : {0.1, 0.3, 0.5, 0.62, 0.9})
        for (const double y : {0.2, 0.7})
          points.emplace_back(x, y);
      const unsigned int interface = 4; // (0.5, 0.2)

      out << "(a) AC against the closed form\n"
          << std::setw(10) << "ratio" << std::setw(11) << "solver"
          << std::setw(7) << "its" << std::setw(14) << "max |error|"
          << std::setw(14) << "|E| error"
          << "\n";
      for (const double ratio : {1e-2, 1., 1e2})
        for (const std::string solver : {"iterative", "direct"})
          {
            const double eps   = ratio * sigma_1 / omega;
            unsigned int its   = 0;
            const auto   v     = solve(*tria, "ac", eps, solver, points, its);
            double       error = 0., E_error = 0.;
            for (unsigned int i = 0; i < points.size(); ++i)
              {
                const auto phi = exact_phi(points[i][0], eps);
                error          = std::max(error,
                                 std::abs(std::complex<double>(v[i].phi_re,
                                                               v[i].phi_im)
                                          - phi));
                if (i / 2 == 2)
                  continue; // E jumps at the interface
                // E = -d phi / dx, constant in each layer.
                const double               h = 1e-3;
                const std::complex<double> E
                  = -(exact_phi(points[i][0] + h, eps)
                      - exact_phi(points[i][0] - h, eps))
                    / (2. * h);
                E_error = std::max(
                  {E_error,
                   std::abs(v[i].E_re[0] - E.real()) + std::abs(v[i].E_re[1]),
                   std::abs(v[i].E_im[0] - E.imag()) + std::abs(v[i].E_im[1])});
              }
            out << std::scientific << std::setprecision(0) << std::setw(10)
                << ratio << std::setw(11) << solver << std::setw(7) << its
                << std::setprecision(2) << std::setw(14) << error
                << std::setw(14) << E_error << "\n";
            const std::string what
              = "ratio " + std::to_string(ratio) + " " + solver;
            ifem_tests::check_close(what + ": phi", error, 0., 1e-8);
            ifem_tests::check_close(what + ": E", E_error, 0., 1e-7);
          }

      out << "(b) AC - DC at the interface as omega eps -> 0\n"
          << std::setw(10) << "ratio" << std::setw(14) << "|AC - DC|"
          << std::setw(14) << "bound"
          << "\n";
      unsigned int its = 0;
      const auto   dc  = solve(*tria, "dc", 0., "iterative", points, its);
      for (const double ratio : {1e-2, 1e-4, 1e-6})
        {
          const double eps = ratio * sigma_1 / omega;
          const auto   ac  = solve(*tria, "ac", eps, "iterative", points, its);
          const std::complex<double> difference
            = std::complex<double>(ac[interface].phi_re, ac[interface].phi_im)
              - V * dc[interface].phi_re;
          const double bound = std::abs(V) * omega
                               * std::abs(eps * sigma_2 - sigma_1 * 4. * eps)
                               / std::pow(sigma_1 + sigma_2, 2);
          out << std::scientific << std::setprecision(0) << std::setw(10)
              << ratio << std::setprecision(3) << std::setw(14)
              << std::abs(difference) << std::setw(14) << bound << "\n";
          const std::string what = "ratio " + std::to_string(ratio);
          ifem_tests::check(what + ": |AC - DC| <= bound",
                            std::abs(difference) <= bound + 1e-10);
          ifem_tests::check(what + ": |AC - DC| >= bound / 2",
                            std::abs(difference) >= 0.5 * bound);
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}

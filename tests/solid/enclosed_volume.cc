// Solid::enclosed_volume(), the volume of a cavity that `Solid/Enclosed
// volume boundaries` close, against exact values:
// 1. the inner surface of a hollow disc (hyper_shell, 8 cells refined once)
//    is the regular 16-gon inscribed in its inner circle, of area
//    8 sin(pi / 8) r^2; that of a 6-cell hollow sphere is the cube
//    inscribed in its inner sphere, of volume (2 r / sqrt 3)^3; the outer
//    surfaces (id 1) give the same with the outer radius;
// 2. after an affine motion x = A X + c of the nodes the value is det(A)
//    times the reference value (the surface is the FE interpolation of the
//    nodes), and enclosed_volume(false) keeps the reference value;
// 3. refusals that name the entry: an id no face has, and faces that are
//    not closed.
#include <ifem/base/exceptions.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <string>

#include "../tests.h"
#include "solid_test_util.h"

using namespace dealii;

namespace
{
  template <int dim>
  std::string
  shell_text(const std::string &ids)
  {
    return std::string("subsection Mesh\n set Grid generator = hyper_shell\n")
           + (dim == 2 ? " set Grid arguments = 0.5, -1 : 1.5 : 2 : 8 : true\n"
                         " set Global refinements = 1\n"
                       : " set Grid arguments = 0.5, -1, 2 : 1.5 : 2 : 6 : "
                         "true\n set Global refinements = 0\n")
           + "end\nsubsection Solid\n set Material = neo-Hookean\n"
           + " set Enclosed volume boundaries = " + ids + "\nend\n";
  }

  template <int dim>
  void
  test_volume(const std::string &id)
  {
    const std::string tag   = std::to_string(dim) + "d, id " + id + ": ";
    const double      r     = id == "0" ? 1.5 : 2.;
    const double      exact = dim == 2 ? 8 * std::sin(numbers::PI / 8) * r * r
                                       : std::pow(2 * r / std::sqrt(3.), 3);
    ParameterHandler  prm;
    auto              solid = make_solid<dim>(prm, shell_text<dim>(id));
    ifem_tests::check_close(tag + "the inscribed polygon's volume at rest",
                            solid->enclosed_volume(),
                            exact,
                            1e-13 * exact);

    // x = A X + c with det A = 1.05 (2d) / 1.07... (3d): shear, stretch
    // and a rotation
    Tensor<2, dim> A;
    Tensor<1, dim> c;
    for (unsigned int i = 0; i < dim; ++i)
      {
        c[i] = 0.3 - 0.25 * i;
        for (unsigned int j = 0; j < dim; ++j)
          A[i][j] = (i == j ? 1.1 - 0.05 * i : 0.) + 0.1 * std::sin(i + 2. * j);
      }
    const auto                  X = solid->reference_positions();
    std::vector<Tensor<1, dim>> u(X.size());
    for (unsigned int a = 0; a < X.size(); ++a)
      u[a] = A * X[a] + c - X[a];
    solid->set_displacement(solid->nodal_to_dof_vector(u));
    ifem_tests::check_close(tag + "after x = A X + c: det(A) times",
                            solid->enclosed_volume(),
                            determinant(A) * exact,
                            1e-12 * exact);
    ifem_tests::check_close(tag + "enclosed_volume(false) is the reference",
                            solid->enclosed_volume(false),
                            exact,
                            1e-13 * exact);
  }

  template <int dim>
  void
  expect_refusal(const std::string &text, const std::string &message)
  {
    bool right = false;
    try
      {
        ParameterHandler prm;
        make_solid<dim>(prm, text);
      }
    catch (const ifem::InputError &e)
      {
        right = std::string(e.what()).find(message) != std::string::npos;
        std::cout << "  refused: " << e.what() << std::endl;
      }
    ifem_tests::check(std::to_string(dim) + "d: refused with '" + message + "'",
                      right);
  }

  template <int dim>
  void
  test_refusals()
  {
    const std::string entry = "Solid/Enclosed volume boundaries: ";
    expect_refusal<dim>(shell_text<dim>("7"), entry + "the solid mesh has no");
    expect_refusal<dim>(
      std::string("subsection Mesh\n set Grid generator = "
                  "subdivided_hyper_rectangle\n set Grid arguments = ")
        + (dim == 2 ? "2, 2 : 0, 0 : 1, 1" : "2, 2, 2 : 0, 0, 0 : 1, 1, 1")
        + " : true\nend\nsubsection Solid\n"
          " set Enclosed volume boundaries = 0, 2\nend\n",
      entry + "the faces do not close a volume");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string id : {"0", "1"})
    {
      test_volume<2>(id);
      test_volume<3>(id);
    }
  test_refusals<2>();
  test_refusals<3>();
  return ifem_tests::exit_code();
}

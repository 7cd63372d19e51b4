// Clear errors instead of NaNs: a point outside the fluid domain and a
// singular moment matrix (dilation too small for the mesh) are InputErrors
// that name the point index and its coordinates; so are an unknown kernel,
// a non-positive dilation, a fluid element without Q1 velocity. Also: a
// changed mesh is detected and the transfer rebuilds, and move_points()
// without a rebuild refuses.
#include <deal.II/base/parameter_handler.h>

#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace coupling_tests;

namespace
{
  bool
  contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }

  template <int dim>
  void
  run()
  {
    Fluid<dim>              fluid(MeshKind::adaptive, 3);
    std::vector<Point<dim>> points = random_points<dim>(10, false);
    const std::string       d      = std::to_string(dim) + "d ";

    // outside: a point beyond x = 1, one before x = 0
    for (const std::string kernel : {"rkpm", "fe", "peskin4"})
      {
        auto p              = points;
        p[7][0]             = 1.25;
        p[7][1]             = 0.5;
        const std::string e = error_of([&]() {
          ifem::coupling::Transfer<dim> t(kernel);
          t.reinit(fluid.dof_handler, fluid.constraints, p);
        });
        std::cout << d << kernel << ": " << e << std::endl;
        ifem_tests::check(d + kernel + " outside point named",
                          contains(e, "point 7 at (1.25, 0.5")
                            && contains(e, "outside"));
      }
    {
      auto p              = points;
      p[3][1]             = -1e-6;
      const std::string e = error_of([&]() {
        ifem::coupling::Transfer<dim> t("rkpm");
        t.reinit(fluid.dof_handler, fluid.constraints, p);
      });
      std::cout << d << "rkpm: " << e << std::endl;
      ifem_tests::check(d + "just outside named",
                        contains(e, "point 3 at (") && contains(e, "-1e-06"));
    }

    // singular moment matrix: with c = 0.3 the window of a node reaches 0.6
    // h, so a point at a node sees only that node (M has rank 1) and a point
    // at an edge midpoint sees two (rank 2)
    for (const double offset : {0., 0.5})
      {
        // cell centres of the unrefined part see 2^dim nodes: fine
        std::vector<Point<dim>> p;
        for (unsigned int i = 0; i < 6; ++i)
          {
            Point<dim> y;
            for (unsigned int k = 0; k < dim; ++k)
              y[k] = 0.625 + 0.25 * ((i >> k) & 1);
            p.push_back(y);
          }
        Point<dim> x;
        for (unsigned int k = 0; k < dim; ++k)
          x[k] = 0.75; // a node of the unrefined part (h = 1/4)
        x[0] += offset / 4;
        p[4]                = x;
        const std::string e = error_of([&]() {
          ifem::coupling::Transfer<dim> t("rkpm", 0.3);
          t.reinit(fluid.dof_handler, fluid.constraints, p);
        });
        std::cout << d << "c=0.3: " << e << std::endl;
        ifem_tests::check(d + "singular moment matrix named",
                          contains(e, "point 4 at (0.")
                            && contains(e, "singular")
                            && contains(e, "Dilation factor"));
        // the same point with the default dilation is fine, and finite
        ifem::coupling::Transfer<dim> t("rkpm");
        t.reinit(fluid.dof_handler, fluid.constraints, p);
        const auto                  v = fluid.field([](const Point<dim> &y) {
          Tensor<1, dim> r;
          r[0] = y[0];
          return r;
        });
        std::vector<Tensor<1, dim>> values;
        t.interpolate(v, values);
        ifem_tests::check_close(d + "default dilation at the node",
                                values[4][0],
                                p[4][0],
                                1e-12);
      }

    // bad parameters
    {
      const std::string e
        = error_of([]() { ifem::coupling::Transfer<dim> t("gaussian"); });
      std::cout << d << e << std::endl;
      ifem_tests::check(d + "unknown kernel named",
                        contains(e, "Coupling/Kernel")
                          && contains(e, "gaussian"));
      const std::string e2
        = error_of([]() { ifem::coupling::Transfer<dim> t("rkpm", 0.); });
      std::cout << d << e2 << std::endl;
      ifem_tests::check(d + "zero dilation named",
                        contains(e2, "Coupling/Dilation factor"));

      ParameterHandler prm;
      ifem::coupling::Transfer<dim>::declare_parameters(prm);
      prm.parse_input_from_string("subsection Coupling\n set Kernel = fe\n"
                                  " set Dilation factor = 1.7\nend\n");
      ifem::coupling::Transfer<dim> t(prm);
      ifem_tests::check(d + "kernel from prm",
                        t.get_kernel().name() == "fe"
                          && t.get_dilation_factor() == 1.7);
    }

    // a fluid element without Q1 velocity components
    {
      parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
      GridGenerator::hyper_cube(tria);
      tria.refine_global(2);
      FESystem<dim>   fe(FE_Q<dim>(2), dim);
      DoFHandler<dim> dh(tria);
      dh.distribute_dofs(fe);
      AffineConstraints<double> c;
      c.close();
      const std::string e = error_of([&]() {
        ifem::coupling::Transfer<dim> t("rkpm");
        t.reinit(dh, c, points);
      });
      std::cout << d << e << std::endl;
      ifem_tests::check(d + "Q2 velocity refused", contains(e, "FE_Q(1)"));
      const std::string e3 = error_of([&]() {
        ifem::coupling::Transfer<dim> t("rkpm");
        t.reinit(fluid.dof_handler, fluid.constraints, points, dim);
      });
      std::cout << d << e3 << std::endl;
      ifem_tests::check(d + "missing velocity components refused",
                        contains(e3, "velocity components"));
    }

    // the mesh changes under the transfer: detected and rebuilt by reinit(),
    // refused by move_points()
    {
      Fluid<dim>                    f(MeshKind::uniform, 2);
      ifem::coupling::Transfer<dim> t("rkpm");
      t.reinit(f.dof_handler, f.constraints, points);
      const auto n_weights = t.n_local_weights();
      f.tria.refine_global(1);
      f.reset_dofs();
      const std::string e = error_of([&]() { t.move_points(points); });
      std::cout << d << e << std::endl;
      ifem_tests::check(d + "stale mesh refused", contains(e, "mesh changed"));
      t.reinit(f.dof_handler, f.constraints, points);
      ifem_tests::check(d + "rebuilt on the finer mesh",
                        t.n_local_weights() > n_weights);
      const auto                  v = f.field([](const Point<dim> &y) {
        Tensor<1, dim> r;
        for (unsigned int k = 0; k < dim; ++k)
          r[k] = 1. + y[k];
        return r;
      });
      std::vector<Tensor<1, dim>> values;
      t.interpolate(v, values);
      double err = 0;
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = 0; k < dim; ++k)
          err = std::max(err, std::abs(values[i][k] - 1. - points[i][k]));
      ifem_tests::check_close(d + "linear field after the rebuild",
                              err,
                              0.,
                              1e-12);
    }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run<2>();
  run<3>();
  return ifem_tests::exit_code();
}

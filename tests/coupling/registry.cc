// A kernel defined outside the coupling component: one class and one
// IFEM_REGISTER_COUPLING_KERNEL make it selectable by name, in code and in
// `Coupling/Kernel`. The example is the linear B-spline window of half
// width 2h (phi_J = dV_J prod_d hat(y_d / h_d) / h_d, hat(z) = (1 - |z|/2)/2),
// which reproduces constants in the interior of a uniform mesh. Also: the
// built-in kernels are registered, get_kernel() is the strategy by name,
// and TransferParameters validates.
#include <ifem/base/exceptions.h>
#include <ifem/coupling/kernels.h>

#include <deal.II/base/parameter_handler.h>

#include <iostream>

#include "../tests.h"
#include "common.h"

namespace
{
  template <int dim>
  class HatKernel : public ifem::coupling::WindowKernel<dim>
  {
  public:
    explicit HatKernel(const ifem::coupling::TransferParameters &)
    {}

    std::string
    name() const override
    {
      return "hat";
    }

    double
    dilation() const override
    {
      return 1.;
    }

    double
    window(const double z) const override
    {
      return std::max(0., 1. - std::abs(z) / 2.) / 2.;
    }
  };

  IFEM_REGISTER_COUPLING_KERNEL("hat",
                                "linear B-spline of half width 2h",
                                HatKernel)
} // namespace

using namespace coupling_tests;

namespace
{
  template <int dim>
  void
  run()
  {
    const std::string d = std::to_string(dim) + "d ";
    ifem_tests::check(d + "registered kernels",
                      ifem::coupling::KernelRegistry::names()
                        == "fe|hat|peskin4|rkpm");

    // from a parameter file, through the Selection of the registry
    ParameterHandler prm;
    ifem::coupling::TransferParameters::declare_parameters(prm);
    prm.parse_input_from_string(
      "subsection Coupling\n set Kernel = hat\nend\n");
    ifem::coupling::TransferParameters parameters;
    parameters.parse_parameters(prm);
    ifem::coupling::Transfer<dim> transfer(parameters);
    ifem_tests::check(d + "kernel by name",
                      transfer.get_kernel().name() == "hat");
    ifem_tests::check(d + "a window kernel",
                      dynamic_cast<const ifem::coupling::WindowKernel<dim> *>(
                        &transfer.get_kernel())
                        != nullptr);

    const unsigned int      level = dim == 2 ? 4 : 3;
    Fluid<dim>              fluid(MeshKind::uniform, level);
    const double            h = 1. / (1 << level);
    std::vector<Point<dim>> inner;
    for (const auto &p : random_points<dim>(100, false, 5))
      {
        bool is_inner = true;
        for (unsigned int k = 0; k < dim; ++k)
          is_inner = is_inner && p[k] > 2 * h && p[k] < 1 - 2 * h;
        if (is_inner)
          inner.push_back(p);
      }
    transfer.reinit(fluid.dof_handler, fluid.constraints, inner);
    const auto [e0, e1] = reproduction_error(transfer);
    for (unsigned int i = 0; i < transfer.n_points(); ++i)
      for (const auto &w : transfer.local_weights(i))
        ifem_tests::check(d + "hat support",
                          (w.first - inner[i]).norm_square()
                            < dim * 4 * h * h * (1 + 1e-12));
    std::cout << d << "hat, " << inner.size()
              << " interior points: max|sum phi - 1| = " << e0
              << ", max|sum phi (x_J - x)| = " << e1 << std::endl;
    ifem_tests::check_close(d + "hat sum phi", e0, 0., 1e-12);
    ifem_tests::check_close(d + "hat sum phi x_J", e1, 0., 1e-12);

    // the built-in strategies by their names
    for (const std::string name : {"rkpm", "fe", "peskin4"})
      ifem_tests::check(d + name,
                        ifem::coupling::Transfer<dim>(name).get_kernel().name()
                          == name);
    ifem_tests::check(d + "rkpm is RKPMKernel",
                      dynamic_cast<const ifem::coupling::RKPMKernel<dim> *>(
                        &ifem::coupling::Transfer<dim>().get_kernel())
                        != nullptr);

    // validation
    ifem::coupling::TransferParameters bad;
    bad.kernel          = "gaussian";
    const std::string e = error_of([&]() { bad.validate(); });
    ifem_tests::check(d + "unknown kernel lists the known ones",
                      e.find("Coupling/Kernel") != std::string::npos
                        && e.find("fe, hat, peskin4, rkpm")
                             != std::string::npos);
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

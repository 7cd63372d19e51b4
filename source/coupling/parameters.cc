#include <ifem/base/exceptions.h>
#include <ifem/coupling/kernel.h>
#include <ifem/coupling/parameters.h>

#include <string>

namespace ifem
{
  namespace coupling
  {
    void
    TransferParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Coupling");
      prm.declare_entry("Kernel",
                        "rkpm",
                        Patterns::Selection(KernelRegistry::names()),
                        "The discrete delta function: "
                          + KernelRegistry::descriptions() + ".");
      prm.declare_entry(
        "Dilation factor",
        "1.2",
        Patterns::Double(0.),
        "rkpm: the dilation a = c h of the window of each fluid node, per "
        "direction, h the largest extent of the cells around the node; the "
        "support is |y_d| < 2 a_d. Below about 0.5 the moment matrix of a "
        "point can become singular.");
      prm.leave_subsection();
    }



    void
    TransferParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Coupling");
      kernel          = prm.get("Kernel");
      dilation_factor = prm.get_double("Dilation factor");
      prm.leave_subsection();
      validate();
    }



    void
    TransferParameters::validate() const
    {
      KernelRegistry::get(kernel);
      if (!(dilation_factor > 0.))
        throw InputError("Coupling/Dilation factor: must be positive, got "
                         + std::to_string(dilation_factor));
    }
  } // namespace coupling
} // namespace ifem

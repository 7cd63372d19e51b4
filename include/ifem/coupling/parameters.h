/**
 * @file
 * The .prm entries of the coupling component (subsection `Coupling`).
 */
#ifndef ifem_coupling_parameters_h
#define ifem_coupling_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace ifem
{
  namespace coupling
  {
    using namespace dealii;

    /**
     * The parameters of a Transfer: which discrete delta function and its
     * dilation. Filled in code directly, or read from subsection `Coupling`
     * with declare_parameters() and parse_parameters().
     */
    struct TransferParameters
    {
      /**
       * `Coupling/Kernel`: the name of a kernel in the KernelRegistry
       * (built in: `rkpm`, `fe`, `peskin4`).
       */
      std::string kernel = "rkpm";

      /**
       * `Coupling/Dilation factor`: c in a = c h of the rkpm window. Must be
       * positive for every kernel.
       */
      double dilation_factor = 1.2;

      /**
       * Declares subsection `Coupling`: `Kernel` (a selection of the
       * registered kernels) and `Dilation factor`.
       */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads subsection `Coupling` and validates it (see validate()).
       */
      void
      parse_parameters(ParameterHandler &prm);

      /**
       * InputError naming `Coupling/Kernel` if no kernel of that name is
       * registered, or `Coupling/Dilation factor` if it is not positive.
       */
      void
      validate() const;
    };
  } // namespace coupling
} // namespace ifem

#endif

/**
 * @file
 * The built-in discrete delta functions (registered as `rkpm`, `fe`,
 * `peskin4`) and their one-dimensional windows.
 */
#ifndef ifem_coupling_kernels_h
#define ifem_coupling_kernels_h

#include <ifem/coupling/kernel.h>

#include <string>

namespace ifem
{
  namespace coupling
  {
    /** The cubic B-spline window w(z) (support |z| < 2, integral 1). */
    double
    cubic_bspline(const double z);

    /** Peskin's 4-point function phi(r) (support |r| < 2, integral 1). */
    double
    peskin4(const double r);

    /**
     * `fe`: phi_J(x) = N_J(x), the Q1 shape functions of the locally owned
     * cell that holds x (the cell with the smallest CellId among the
     * candidates; across ranks, the lowest rank). Reproduces constants and
     * linear functions on any mesh.
     */
    template <int dim>
    class FEKernel : public Kernel<dim>
    {
    public:
      explicit FEKernel(const TransferParameters &parameters = {});

      std::string
      name() const override;

      /** Zero: only the holding cell's nodes. */
      double
      support_radius() const override;

      /** The rows KernelData::cell_values. */
      void
      compute_weights(const KernelData<dim> &data,
                      WeightRows<double>    &weights) const override;
    };

    /**
     * `rkpm`: the reproducing kernel. Cubic B-spline window of dilation
     * a = c h per node and direction, times the nodal volume, with the
     * linear correction phi_J(x) = [M^-1 e_1] . p(y) Phi_a(y) dV_J, where
     * p(y) = (1, y_1, .., y_d), y = x_J - x, and M(x) = sum_J p p^T Phi_a dV_J
     * is summed over all ranks. Reproduces constants and linear functions
     * on any mesh.
     */
    template <int dim>
    class RKPMKernel : public WindowKernel<dim>
    {
    public:
      /**
       * c = @p parameters.dilation_factor (InputError naming
       * `Coupling/Dilation factor` unless positive).
       */
      explicit RKPMKernel(const TransferParameters &parameters = {});

      std::string
      name() const override;

      /** c. */
      double
      dilation() const override;

      /** cubic_bspline(). */
      double
      window(const double z) const override;

    protected:
      /**
       * The moment-matrix correction. M is singular (InputError naming the
       * point and `Coupling/Dilation factor`) when the nodes in the support
       * of a point lie on a hyperplane.
       */
      void
      correct(const KernelData<dim> &data,
              WeightRows<double>    &weights) const override;

    private:
      double dilation_factor;
    };

    /**
     * `peskin4`: Peskin's 4-point function scaled by the cell size h_J of
     * each node, times the nodal volume, no correction. Reproduces
     * constants and linear functions only on a uniform mesh away from the
     * boundary; there to compare with.
     */
    template <int dim>
    class Peskin4Kernel : public WindowKernel<dim>
    {
    public:
      explicit Peskin4Kernel(const TransferParameters &parameters = {});

      std::string
      name() const override;

      /** One. */
      double
      dilation() const override;

      /** peskin4(). */
      double
      window(const double z) const override;
    };
  } // namespace coupling
} // namespace ifem

#endif

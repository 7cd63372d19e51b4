#include <ifem/coupling/kernels.h>

namespace ifem
{
  namespace coupling
  {
    template <int dim>
    FEKernel<dim>::FEKernel(const TransferParameters &)
    {}



    template <int dim>
    std::string
    FEKernel<dim>::name() const
    {
      return "fe";
    }



    template <int dim>
    double
    FEKernel<dim>::support_radius() const
    {
      return 0.;
    }



    template <int dim>
    void
    FEKernel<dim>::compute_weights(const KernelData<dim> &data,
                                   WeightRows<double>    &weights) const
    {
      weights = data.cell_values;
    }



    template class FEKernel<2>;
    template class FEKernel<3>;

    IFEM_REGISTER_COUPLING_KERNEL(
      "fe",
      "the shape functions of the fluid cell that holds the point",
      FEKernel)
  } // namespace coupling
} // namespace ifem

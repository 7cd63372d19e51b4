#include <ifem/coupling/kernels.h>

#include <algorithm>
#include <cmath>

namespace ifem
{
  namespace coupling
  {
    double
    peskin4(const double x)
    {
      const double r = std::abs(x);
      if (r < 1.)
        return (3. - 2. * r + std::sqrt(1. + 4. * r - 4. * r * r)) / 8.;
      if (r < 2.)
        return (5. - 2. * r
                - std::sqrt(std::max(0., -7. + 12. * r - 4. * r * r)))
               / 8.;
      return 0.;
    }



    template <int dim>
    Peskin4Kernel<dim>::Peskin4Kernel(const TransferParameters &)
    {}



    template <int dim>
    std::string
    Peskin4Kernel<dim>::name() const
    {
      return "peskin4";
    }



    template <int dim>
    double
    Peskin4Kernel<dim>::dilation() const
    {
      return 1.;
    }



    template <int dim>
    double
    Peskin4Kernel<dim>::window(const double z) const
    {
      return peskin4(z);
    }



    template class Peskin4Kernel<2>;
    template class Peskin4Kernel<3>;

    IFEM_REGISTER_COUPLING_KERNEL("peskin4",
                                  "Peskin's 4-point kernel on the local cell "
                                  "size",
                                  Peskin4Kernel)
  } // namespace coupling
} // namespace ifem

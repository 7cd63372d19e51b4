#include <ifem/base/exceptions.h>
#include <ifem/coupling/kernel.h>

#include <iterator>
#include <map>

#include <boost/geometry/index/rtree.hpp>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      namespace bgi = boost::geometry::index;

      std::map<std::string, KernelRegistry::Entry> &
      registry()
      {
        static std::map<std::string, KernelRegistry::Entry> entries;
        return entries;
      }

      template <int dim>
      std::unique_ptr<Kernel<dim>>
      create(const KernelRegistry::Entry &entry,
             const TransferParameters    &parameters);

      template <>
      std::unique_ptr<Kernel<2>>
      create<2>(const KernelRegistry::Entry &entry,
                const TransferParameters    &parameters)
      {
        return entry.create_2d(parameters);
      }

      template <>
      std::unique_ptr<Kernel<3>>
      create<3>(const KernelRegistry::Entry &entry,
                const TransferParameters    &parameters)
      {
        return entry.create_3d(parameters);
      }
    } // namespace



    bool
    KernelRegistry::add(Entry entry)
    {
      const std::string name = entry.name;
      registry()[name]       = std::move(entry);
      return true;
    }



    const KernelRegistry::Entry &
    KernelRegistry::get(const std::string &name)
    {
      const auto it = registry().find(name);
      if (it == registry().end())
        throw InputError("Coupling/Kernel: unknown kernel '" + name
                         + "' (known: " + names(", ") + ")");
      return it->second;
    }



    std::string
    KernelRegistry::names(const std::string &separator)
    {
      std::string result;
      for (const auto &[name, entry] : registry())
        result += (result.empty() ? "" : separator) + name;
      return result;
    }



    std::string
    KernelRegistry::descriptions()
    {
      std::string result;
      for (const auto &[name, entry] : registry())
        result += (result.empty() ? "" : ", ") + name + " (" + entry.description
                  + ")";
      return result;
    }



    template <int dim>
    std::unique_ptr<Kernel<dim>>
    create_kernel(const TransferParameters &parameters)
    {
      return create<dim>(KernelRegistry::get(parameters.kernel), parameters);
    }



    template <int dim>
    double
    WindowKernel<dim>::support_radius() const
    {
      return 2. * dilation();
    }



    template <int dim>
    void
    WindowKernel<dim>::compute_weights(const KernelData<dim> &data,
                                       WeightRows<double>    &weights) const
    {
      const FluidNodes<dim> &nodes = data.nodes;
      const double           c     = dilation();
      weights.clear();
      std::vector<std::pair<BoundingBox<dim>, unsigned int>> hits;
      for (const Point<dim> &x : data.points)
        {
          hits.clear();
          nodes.support_tree.query(bgi::intersects(x),
                                   std::back_inserter(hits));
          for (const auto &hit : hits)
            {
              const unsigned int   J     = hit.second;
              const Tensor<1, dim> y     = nodes.position[J] - x;
              double               value = nodes.volume[J];
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const double a = c * nodes.h[J][d];
                  value *= window(y[d] / a) / a;
                }
              if (value == 0.)
                continue;
              weights.add(J, value);
            }
          weights.end_row();
        }
      correct(data, weights);
    }



    template <int dim>
    void
    WindowKernel<dim>::correct(const KernelData<dim> &,
                               WeightRows<double> &) const
    {}



    template class WindowKernel<2>;
    template class WindowKernel<3>;
    template std::unique_ptr<Kernel<2>>
    create_kernel<2>(const TransferParameters &);
    template std::unique_ptr<Kernel<3>>
    create_kernel<3>(const TransferParameters &);
  } // namespace coupling
} // namespace ifem

// Internal to the coupling component: how its error messages name a point.
#ifndef ifem_source_coupling_describe_point_h
#define ifem_source_coupling_describe_point_h

#include <deal.II/base/point.h>

#include <sstream>
#include <string>

namespace ifem
{
  namespace coupling
  {
    namespace internal
    {
      /** "point I at (x, y)", with 10 digits. */
      template <int dim>
      std::string
      describe_point(const unsigned int index, const dealii::Point<dim> &p)
      {
        std::ostringstream s;
        s.precision(10);
        s << "point " << index << " at (";
        for (unsigned int d = 0; d < dim; ++d)
          s << (d > 0 ? ", " : "") << p[d];
        s << ")";
        return s.str();
      }
    } // namespace internal
  }   // namespace coupling
} // namespace ifem

#endif

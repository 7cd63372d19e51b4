// Shared by the source files of solid::Solid; not part of the interface.
#ifndef ifem_solid_solid_internal_h
#define ifem_solid_solid_internal_h

#include <string>

namespace ifem
{
  namespace solid
  {
    namespace internal
    {
      /** Thrown inside assembly (on all ranks) when J <= 0 somewhere. */
      struct InvertedElement
      {
        std::string where;
      };
    } // namespace internal
  }   // namespace solid
} // namespace ifem

#endif

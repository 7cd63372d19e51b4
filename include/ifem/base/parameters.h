/**
 * @file
 * Reading a scene's parameters: the command line, a .prm file (or the
 * embedded default scene), `--set` overrides, and the problem registry that
 * maps `Problem type` to a driver.
 */
#ifndef ifem_base_parameters_h
#define ifem_base_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /** What `ifem` was asked to do on its command line. */
  struct CommandLine
  {
    /** The .prm file; empty for the embedded default scene. */
    std::string parameter_file;
    /** `--set Section/Sub/entry=value` pairs (path, value), in order. */
    std::vector<std::pair<std::string, std::string>> overrides;
    /** `--help` or `-h` was given. */
    bool help = false;
    /** `--print-parameters`: write all parameters of the problem and stop. */
    bool print_parameters = false;
  };

  /** Parses argv; throws InputError on an unknown option. */
  CommandLine
  parse_command_line(int argc, char **argv);

  /** The text of a parameter file; throws InputError naming the file. */
  std::string
  read_file(const std::string &filename);

  /**
   * Parses @p text into @p prm, which must have all entries declared: an
   * unknown or misspelled entry, a value out of range, a syntax error all
   * throw an InputError that names @p source_name, the line and the entry.
   * Then applies @p overrides the same way. If @p source_name is a
   * readable file, its folder becomes the input_directory().
   */
  void
  parse_parameters(
    ParameterHandler                                       &prm,
    const std::string                                      &text,
    const std::string                                      &source_name,
    const std::vector<std::pair<std::string, std::string>> &overrides);

  /**
   * The folder (with a trailing '/') of the .prm file parse_parameters()
   * read last, "" for a text that is not a file (the embedded default
   * scene, a test's string): relative file names in the parameters, such
   * as `Mesh/Mesh file`, are tried there when they are not found from the
   * working directory.
   */
  const std::string &
  input_directory();

  /**
   * Sets `Section/Sub/entry` to @p value; throws InputError naming the path
   * if there is no such entry or the value does not match its pattern.
   */
  void
  set_parameter(ParameterHandler  &prm,
                const std::string &path,
                const std::string &value);

  /** The non-empty items of the comma-separated list @p list, trimmed. */
  std::vector<std::string>
  split_names(const std::string &list);

  /** Writes every parameter as used into @p filename (on rank 0 only). */
  void
  write_parameters(const ParameterHandler &prm, const std::string &filename);

  /** A scene driver that ifem can run from a .prm file. */
  class Problem
  {
  public:
    virtual ~Problem() = default;
    /** Runs the problem to the end; throws SolverFailure on failure. */
    virtual void
    run()
      = 0;
  };

  /**
   * The drivers `Problem type` can name. A driver registers itself (once,
   * for both dimensions) with IFEM_REGISTER_PROBLEM in its .cc file.
   */
  struct ProblemRegistry
  {
    struct Entry
    {
      std::string name;
      std::string description;
      /** Declares the problem's entries; the second argument is the text
          of the parameter file, for problems whose entries depend on it
          (e.g. one subsection per solid named in a list). */
      std::function<void(ParameterHandler &, const std::string &)>
        declare_parameters;
      std::function<std::unique_ptr<Problem>(unsigned int, ParameterHandler &)>
        create;
    };

    static std::vector<Entry> &
    entries();

    static const Entry &
    get(const std::string &name);

    /** "fluid|solid|..." for a Patterns::Selection. */
    static std::string
    names();

    static bool
    add(Entry entry);
  };

  /**
   * Declares the entries every problem has at the top level: `Problem type`
   * and `Dimension`.
   */
  void
  declare_top_level_parameters(ParameterHandler &prm);
} // namespace ifem

/**
 * Registers the class template CLASS<dim> under NAME. CLASS must have a
 * static declare_parameters(ParameterHandler&) and a constructor from a
 * parsed ParameterHandler.
 */
#define IFEM_REGISTER_PROBLEM(NAME, DESCRIPTION, CLASS)                        \
  namespace                                                                    \
  {                                                                            \
    const bool ifem_registered_problem_##CLASS = ::ifem::ProblemRegistry::add( \
      {NAME,                                                                   \
       DESCRIPTION,                                                            \
       [](::dealii::ParameterHandler &prm, const std::string &) {              \
         CLASS<2>::declare_parameters(prm);                                    \
       },                                                                      \
       [](unsigned int dim, ::dealii::ParameterHandler &prm)                   \
         -> std::unique_ptr<::ifem::Problem> {                                 \
         if (dim == 2)                                                         \
           return std::make_unique<CLASS<2>>(prm);                             \
         return std::make_unique<CLASS<3>>(prm);                               \
       }});                                                                    \
  }

/**
 * Like IFEM_REGISTER_PROBLEM, for a CLASS whose entries depend on the
 * parameter file: it has a static
 * declare_parameters(ParameterHandler&, const std::string &prm_text), which
 * may peek at the text (ParameterHandler::parse_input_from_string with
 * skip_undefined = true) before declaring.
 */
#define IFEM_REGISTER_PROBLEM_WITH_TEXT(NAME, DESCRIPTION, CLASS)              \
  namespace                                                                    \
  {                                                                            \
    const bool ifem_registered_problem_##CLASS = ::ifem::ProblemRegistry::add( \
      {NAME,                                                                   \
       DESCRIPTION,                                                            \
       [](::dealii::ParameterHandler &prm, const std::string &text) {          \
         CLASS<2>::declare_parameters(prm, text);                              \
       },                                                                      \
       [](unsigned int dim, ::dealii::ParameterHandler &prm)                   \
         -> std::unique_ptr<::ifem::Problem> {                                 \
         if (dim == 2)                                                         \
           return std::make_unique<CLASS<2>>(prm);                             \
         return std::make_unique<CLASS<3>>(prm);                               \
       }});                                                                    \
  }

#endif

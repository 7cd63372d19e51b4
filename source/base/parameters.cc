#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/base/parameters.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <sstream>

namespace ifem
{
  namespace
  {
    // deal.II's ParameterHandler exceptions carry their message in
    // print_info(); what() adds a stack trace the user does not need.
    std::string
    message_of(const std::exception &e)
    {
      if (const auto *dealii_exc = dynamic_cast<const ExceptionBase *>(&e))
        {
          std::ostringstream os;
          dealii_exc->print_info(os);
          std::string s = os.str();
          while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
            s.pop_back();
          return s;
        }
      return e.what();
    }
  } // namespace

  CommandLine
  parse_command_line(int argc, char **argv)
  {
    CommandLine cl;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h")
          cl.help = true;
        else if (arg == "--print-parameters")
          cl.print_parameters = true;
        else if (arg == "--set" || arg.rfind("--set=", 0) == 0)
          {
            std::string assignment;
            if (arg == "--set")
              {
                if (i + 1 >= argc)
                  throw InputError("--set needs an argument "
                                   "Section/Sub/entry=value");
                assignment = argv[++i];
              }
            else
              assignment = arg.substr(6);
            const auto eq = assignment.find('=');
            if (eq == std::string::npos || eq == 0)
              throw InputError("--set " + assignment
                               + ": expected Section/Sub/entry=value");
            cl.overrides.emplace_back(assignment.substr(0, eq),
                                      assignment.substr(eq + 1));
          }
        else if (!arg.empty() && arg[0] == '-')
          throw InputError("unknown option '" + arg + "' (see ifem --help)");
        else if (cl.parameter_file.empty())
          cl.parameter_file = arg;
        else
          throw InputError("more than one parameter file given: '"
                           + cl.parameter_file + "' and '" + arg + "'");
      }
    return cl;
  }

  std::string
  read_file(const std::string &filename)
  {
    std::ifstream in(filename);
    if (!in)
      throw InputError("cannot open the parameter file '" + filename + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  void
  set_parameter(ParameterHandler  &prm,
                const std::string &path,
                const std::string &value)
  {
    const auto parts = Utilities::split_string_list(path, '/');
    if (parts.empty())
      throw InputError("--set: empty parameter path");
    for (unsigned int i = 0; i + 1 < parts.size(); ++i)
      prm.enter_subsection(parts[i]);
    try
      {
        prm.set(parts.back(), value);
      }
    catch (const std::exception &e)
      {
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          prm.leave_subsection();
        throw InputError("--set " + path + "=" + value
                         + ": no such parameter, or an invalid value ("
                         + message_of(e) + ")");
      }
    for (unsigned int i = 0; i + 1 < parts.size(); ++i)
      prm.leave_subsection();
  }

  namespace
  {
    std::string &
    input_directory_storage()
    {
      static std::string directory;
      return directory;
    }
  } // namespace

  const std::string &
  input_directory()
  {
    return input_directory_storage();
  }

  void
  parse_parameters(
    ParameterHandler                                       &prm,
    const std::string                                      &text,
    const std::string                                      &source_name,
    const std::vector<std::pair<std::string, std::string>> &overrides)
  {
    // (set first: the overrides below may name files, too)
    input_directory_storage()
      = std::ifstream(source_name) ? directory_of(source_name) : "";
    try
      {
        prm.parse_input_from_string(text, "", false);
      }
    catch (const std::exception &e)
      {
        std::string msg = message_of(e);
        // deal.II reports the input as "input string"; name the file.
        const std::string generic = "input string";
        for (auto pos = msg.find(generic); pos != std::string::npos;
             pos      = msg.find(generic, pos + source_name.size()))
          msg.replace(pos, generic.size(), source_name);
        throw InputError("error in the parameters of " + source_name + ":\n"
                         + msg);
      }
    for (const auto &[path, value] : overrides)
      set_parameter(prm, path, value);
  }

  std::vector<std::string>
  split_names(const std::string &list)
  {
    std::vector<std::string> names;
    for (const auto &n : Utilities::split_string_list(list, ','))
      if (!n.empty())
        names.push_back(n);
    return names;
  }

  void
  write_parameters(const ParameterHandler &prm, const std::string &filename)
  {
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    std::ofstream out(filename);
    if (!out)
      throw InputError("cannot write '" + filename + "'");
    prm.print_parameters(out, ParameterHandler::PRM);
  }

  std::vector<ProblemRegistry::Entry> &
  ProblemRegistry::entries()
  {
    static std::vector<Entry> list;
    return list;
  }

  bool
  ProblemRegistry::add(Entry entry)
  {
    entries().push_back(std::move(entry));
    return true;
  }

  const ProblemRegistry::Entry &
  ProblemRegistry::get(const std::string &name)
  {
    for (const auto &e : entries())
      if (e.name == name)
        return e;
    throw InputError("Problem type '" + name
                     + "' is not known; known are: " + names());
  }

  std::string
  ProblemRegistry::names()
  {
    std::string s;
    for (const auto &e : entries())
      s += (s.empty() ? "" : "|") + e.name;
    return s;
  }

  void
  declare_top_level_parameters(ParameterHandler &prm)
  {
    // The default is the first registered driver, so that a program linking
    // only some components (a test runner, a user's program) still works.
    const std::string default_problem = ProblemRegistry::entries().empty()
                                          ? std::string("fluid")
                                          : ProblemRegistry::entries()[0].name;
    prm.declare_entry("Problem type",
                      default_problem,
                      Patterns::Selection(ProblemRegistry::names()),
                      "Which driver runs the scene: " + ProblemRegistry::names()
                        + ".");
    prm.declare_entry("Dimension",
                      "2",
                      Patterns::Integer(2, 3),
                      "Space dimension of the scene (2 or 3).");
  }
} // namespace ifem

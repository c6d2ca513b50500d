#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <kessel/base/atomic_file.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace kessel::base
{
  AtomicFile::AtomicFile(const std::string &filename)
    : target(filename)
    , temporary(filename + ".tmp" + std::to_string(::getpid()))
    , out(temporary)
  {
    AssertThrow(out,
                dealii::ExcMessage("Cannot write '" + filename +
                                   "': check that its directory exists and "
                                   "is writable."));
    out.precision(16);
  }



  AtomicFile::~AtomicFile()
  {
    if (!committed)
      {
        out.close();
        std::remove(temporary.c_str());
      }
  }



  std::ostream &
  AtomicFile::stream()
  {
    return out;
  }



  void
  AtomicFile::commit()
  {
    out.flush();
    AssertThrow(out, dealii::ExcMessage("Writing '" + target + "' failed."));
    out.close();
    std::error_code error;
    std::filesystem::rename(temporary, target, error);
    AssertThrow(!error,
                dealii::ExcMessage("Cannot rename the finished output onto '" +
                                   target + "': " + error.message()));
    committed = true;
  }



  const std::string &
  AtomicFile::filename() const
  {
    return target;
  }



  void
  prepare_output_directory(const std::string &directory)
  {
    const auto fail = [&](const std::string &reason) {
      AssertThrow(false,
                  dealii::ExcMessage(
                    "Cannot write into the output directory '" + directory +
                    "' (" + reason +
                    "): choose another Output directory (or "
                    "--output), or make it writable."));
    };
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
      fail(error.message());
    const std::string probe =
      directory + "/.kessel-write-test" + std::to_string(::getpid());
    {
      std::ofstream out(probe);
      out << "kessel\n";
      out.flush();
      if (!out)
        fail("a file cannot be created there");
    }
    std::filesystem::remove(probe, error);
  }



  std::string
  directory_of(const std::string &path)
  {
    const auto parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? "." : parent.string();
  }



  std::string
  resolve_path(const std::string &path, const std::string &directory)
  {
    if (path.empty() || std::filesystem::path(path).is_absolute())
      return path;
    return (std::filesystem::path(directory) / path)
      .lexically_normal()
      .string();
  }



  std::string
  resolve_paths(const std::string &paths, const std::string &directory)
  {
    std::string resolved;
    for (const std::string &path :
         dealii::Utilities::split_string_list(paths, ','))
      resolved += (resolved.empty() ? "" : ",") + resolve_path(path, directory);
    return resolved;
  }
} // namespace kessel::base

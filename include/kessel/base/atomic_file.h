#ifndef KESSEL_BASE_ATOMIC_FILE_H
#define KESSEL_BASE_ATOMIC_FILE_H

#include <fstream>
#include <string>

namespace kessel::base
{
  /**
   * An output file that appears only when complete: it is written to a
   * temporary file beside the target and renamed onto it by commit(). If the
   * run fails before commit(), the temporary file is removed and an existing
   * file of the same name stays untouched, so no result is half-written or
   * lost.
   */
  class AtomicFile
  {
  public:
    explicit AtomicFile(const std::string &filename);
    ~AtomicFile();

    std::ostream &
    stream();

    /// Flushes, checks for write errors and renames onto the target.
    void
    commit();

    const std::string &
    filename() const;

  private:
    std::string   target;
    std::string   temporary;
    std::ofstream out;
    bool          committed = false;
  };

  /// Directory part of @p path ("." if none).
  std::string
  directory_of(const std::string &path);

  /**
   * Creates the output directory @p directory if needed and writes and
   * removes a probe file in it, so that a run whose results could not be
   * written fails at its start, not after hours of computing; throws with
   * the directory and the reason otherwise.
   */
  void
  prepare_output_directory(const std::string &directory);

  /// @p path if absolute, else relative to @p directory.
  std::string
  resolve_path(const std::string &path, const std::string &directory);

  /// Each path of a comma-separated list resolved as resolve_path() does.
  std::string
  resolve_paths(const std::string &paths, const std::string &directory);
} // namespace kessel::base

#endif

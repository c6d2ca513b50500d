#ifndef KESSEL_BASE_CHECKPOINT_FILE_H
#define KESSEL_BASE_CHECKPOINT_FILE_H

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <functional>
#include <ostream>
#include <sstream>
#include <string>

namespace kessel::base
{
  /**
   * Writes @p data (a serialised run state) to
   * @p directory/checkpoint-<step>.bin between a format mark and an end
   * mark, under a temporary name renamed when complete (a crash while
   * writing leaves the previous checkpoints intact), then removes all but
   * the newest @p keep. Returns the file name.
   */
  std::string
  write_checkpoint_file(const std::string  &directory,
                        const unsigned long step,
                        const std::string  &data,
                        const unsigned int  keep);

  /// Writes @p data to @p filename between the same marks and in the same
  /// safe way as a checkpoint (a finished stage's record).
  void
  write_record_file(const std::string &filename, const std::string &data);

  /// The data of a file write_record_file() wrote; false if the file is
  /// missing or not complete.
  bool
  read_record_file(const std::string &filename, std::string &data);

  /// How many checkpoint-<step>.bin files of @p directory are complete.
  unsigned int
  count_readable_checkpoint_files(const std::string &directory);

  /// A 64-bit FNV-1a hash of @p text in hex (stable across builds), to
  /// tell whether a stage's parameters or outputs changed.
  std::string
  fingerprint(const std::string &text);

  /// "<bytes>:<fingerprint>" of a file's content; "missing" without it.
  std::string
  file_fingerprint(const std::string &filename);

  /// Removes every checkpoint-<step>.bin of @p directory (a new run's
  /// start: an earlier run's checkpoints would be resumed instead of its
  /// own); returns how many there were.
  unsigned int
  remove_checkpoint_files(const std::string &directory);

  /**
   * Hands the data of the newest checkpoint in @p directory to @p load; if
   * the file is incomplete or @p load throws, says so on @p log and tries
   * the next older one. Returns the file that loaded; throws if none does.
   */
  std::string
  read_latest_checkpoint_file(
    const std::string                              &directory,
    const std::function<void(const std::string &)> &load,
    std::ostream                                   &log);

  /// The bytes of @p object in a boost binary archive (what a checkpoint
  /// file holds).
  template <class T>
  std::string
  serialise(const T &object)
  {
    std::ostringstream data;
    {
      boost::archive::binary_oarchive archive(data);
      archive << object;
    }
    return data.str();
  }

  /// Reads @p object back from the bytes serialise() made.
  template <class T>
  void
  deserialise(const std::string &data, T &object)
  {
    std::istringstream              in(data);
    boost::archive::binary_iarchive archive(in);
    archive >> object;
  }
} // namespace kessel::base

#endif

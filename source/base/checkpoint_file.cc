#include <deal.II/base/exceptions.h>

#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

namespace kessel::base
{
  namespace
  {
    const std::string head_mark = "kessel-checkpoint-1\n", end_mark = "\nend\n";

    /// (step, path) of the checkpoints in @p directory, oldest first.
    std::vector<std::pair<unsigned long, std::string>>
    checkpoints(const std::string &directory)
    {
      std::vector<std::pair<unsigned long, std::string>> found;
      if (!std::filesystem::is_directory(directory))
        return found;
      const std::regex name("checkpoint-([0-9]+)\\.bin");
      std::smatch      match;
      for (const auto &entry : std::filesystem::directory_iterator(directory))
        {
          const std::string file = entry.path().filename().string();
          if (std::regex_match(file, match, name))
            found.emplace_back(std::stoul(match[1]), entry.path().string());
        }
      std::sort(found.begin(), found.end());
      return found;
    }

    /// The data between the marks of @p text; throws if it is not whole.
    std::string
    unwrap(const std::string &text)
    {
      AssertThrow(text.compare(0, head_mark.size(), head_mark) == 0,
                  dealii::ExcMessage("not a Kessel checkpoint"));
      std::size_t       used = 0;
      const std::size_t size = std::stoul(text.substr(head_mark.size()), &used);
      const std::size_t start = head_mark.size() + used + 1;
      AssertThrow(start + size + end_mark.size() == text.size() &&
                    text.compare(start + size, end_mark.size(), end_mark) == 0,
                  dealii::ExcMessage("the file is incomplete"));
      return text.substr(start, size);
    }

    std::string
    read_whole(const std::string &filename)
    {
      std::ifstream in(filename, std::ios::binary);
      AssertThrow(in, dealii::ExcMessage("cannot open " + filename));
      return std::string((std::istreambuf_iterator<char>(in)),
                         std::istreambuf_iterator<char>());
    }
  } // namespace



  void
  write_record_file(const std::string &filename, const std::string &data)
  {
    AtomicFile file(filename);
    file.stream() << head_mark << data.size() << '\n' << data << end_mark;
    file.commit();
  }



  bool
  read_record_file(const std::string &filename, std::string &data)
  {
    if (!std::filesystem::is_regular_file(filename))
      return false;
    try
      {
        data = unwrap(read_whole(filename));
        return true;
      }
    catch (const std::exception &)
      {
        return false;
      }
  }



  unsigned int
  count_readable_checkpoint_files(const std::string &directory)
  {
    unsigned int n = 0;
    std::string  data;
    for (const auto &[step, path] : checkpoints(directory))
      n += read_record_file(path, data);
    return n;
  }



  std::string
  fingerprint(const std::string &text)
  {
    // FNV-1a, 64 bit: stable across compilers and runs (std::hash is not).
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : text)
      {
        h ^= c;
        h *= 1099511628211ull;
      }
    std::ostringstream s;
    s << std::hex << std::setw(16) << std::setfill('0') << h;
    return s.str();
  }



  std::string
  file_fingerprint(const std::string &filename)
  {
    if (!std::filesystem::is_regular_file(filename))
      return "missing";
    return std::to_string(std::filesystem::file_size(filename)) + ":" +
           fingerprint(read_whole(filename));
  }



  std::string
  write_checkpoint_file(const std::string  &directory,
                        const unsigned long step,
                        const std::string  &data,
                        const unsigned int  keep)
  {
    const std::string filename =
      directory + "/checkpoint-" + std::to_string(step) + ".bin";
    write_record_file(filename, data);
    auto existing = checkpoints(directory);
    while (existing.size() > std::max(1u, keep))
      {
        std::filesystem::remove(existing.front().second);
        existing.erase(existing.begin());
      }
    return filename;
  }



  unsigned int
  remove_checkpoint_files(const std::string &directory)
  {
    const auto found = checkpoints(directory);
    for (const auto &[step, path] : found)
      std::filesystem::remove(path);
    return found.size();
  }



  std::string
  read_latest_checkpoint_file(
    const std::string                              &directory,
    const std::function<void(const std::string &)> &load,
    std::ostream                                   &log)
  {
    const auto found = checkpoints(directory);
    AssertThrow(
      !found.empty(),
      dealii::ExcMessage(
        "Resume: no checkpoint-<step>.bin in '" + directory +
        "' (runs write them there: 3D runs every Checkpoint/Wall time "
        "between checkpoints (30 min by default) and Steps between "
        "checkpoints, at the end of every cycle of a run until periodic "
        "and when a step fails for good; 0D and 1D runs into an output "
        "directory every 30 minutes of wall time (--checkpoint-minutes) "
        "and, until periodic, at the end of every cycle)."));
    for (auto it = found.rbegin(); it != found.rend(); ++it)
      {
        try
          {
            load(unwrap(read_whole(it->second)));
            return it->second;
          }
        catch (const std::exception &)
          {
            log << "Resume: " << it->second
                << " cannot be read, trying an older checkpoint\n";
          }
      }
    AssertThrow(false,
                dealii::ExcMessage("Resume: no checkpoint in '" + directory +
                                   "' can be read."));
    return {};
  }
} // namespace kessel::base

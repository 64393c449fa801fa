#pragma once
// Files an interrupted run leaves behind: the writers of frames write to hidden files beside
// their target and rename them when complete (video_encoder.h: `.NAME.partial-PID` and its
// `.log`; io/image_io.h: `.NAME.tmp-PID-N`). A run that is killed (a killed MPI rank 0, a
// signal) leaves them; the next run into the same folder removes those of processes that no
// longer exist (docs/animation.md "Interrupted runs").
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace focal {

/// The writer's process id in a hidden partial-file name whose target is NAME
/// (`.NAME.partial-PID`, `.NAME.partial-PID.log`, `.NAME.tmp-PID-N`), and NAME; nullopt for
/// any other name.
struct PartialFile {
  std::string target; ///< NAME, the file being written
  long pid = 0;       ///< the process that wrote it
};
std::optional<PartialFile> parse_partial_name(const std::string& file_name);

/// Whether process `pid` exists on this machine (kill(pid, 0)).
bool process_alive(long pid);

/// Removes the partial files in `folder` whose target `belongs` accepts and whose writer no
/// longer runs on this machine (a live writer's files are kept); returns the removed paths,
/// sorted. A folder that does not exist has none.
std::vector<std::string> remove_stale_partials(const std::filesystem::path& folder,
                                               const std::function<bool(const std::string& target)>& belongs);

} // namespace focal

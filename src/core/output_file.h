// All-or-nothing output files, for everything unilight writes: render --out (one PNG, or a sheet
// and one PNG per technique), bench --out-dir, compare --diff and the viewer's screenshots.
//
//   core::OutputSet out("--out", {scenePath});    // outputs may not be these inputs
//   out.check("shots/frame.png");                  // before the work: Error(InvalidArgument)
//   ...render...
//   out.add("shots/frame.png", core::encodePng(image, "shots/frame.png"));  // a hidden temporary beside the target
//   out.commit();                                  // every target renamed into place, or none
//
// Each file is written whole to a short hidden temporary in its target's folder (".ul-XXXXXX",
// so any legal target name works) and renamed onto the target only once every file of the set
// has been written. A failure, a full disk or SIGINT/SIGTERM leaves the old files, or none, and
// no temporary: a fixed-size table of live temporaries is unlinked by a signal handler.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "unilight/engine.h"

namespace unilight::core {

// The PNG encoding of an image (stb_image_write). Error(InvalidArgument) if the image is empty or
// its pixel count does not match its size.
std::vector<uint8_t> encodePng(const Image& image, const std::string& nameForErrors);

class OutputSet {
 public:
  // `option` names the outputs in messages ("--out", "--diff"); `inputs` are files the outputs
  // must not be (compared by device and inode, not by name).
  explicit OutputSet(std::string option = "output", std::vector<std::string> inputs = {});
  ~OutputSet();  // removes the temporaries of a set that was not committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Why `path` cannot be an output, or an empty string: it exists and is not a regular file
  // (directory, FIFO, device, symlink), a folder on its way exists and is not a folder, its name
  // is longer than NAME_MAX, or it is one of the inputs.
  std::string unwritableReason(const std::string& path) const;
  // Throws Error(InvalidArgument, "<option> <path>: <reason>") when unwritableReason says so.
  void check(const std::string& path) const;

  // With true, add() creates a target's missing folders (the CLI's --out a/b/c.png); off by default.
  void createMissingFolders(bool create) { createFolders_ = create; }

  // Checks the target again and writes `bytes` to a temporary beside it. Error(Io) naming the path (and the system's reason: "No space left on device") if it cannot;
  // the set's temporaries are then removed.
  void add(const std::string& path, const std::vector<uint8_t>& bytes);
  // Renames every temporary onto its target, in the order added. Error(Io) naming the file if a
  // rename fails: the temporaries left are removed, and so are the targets this set had created.
  void commit();
  // The targets added, in order.
  const std::vector<std::string>& targets() const { return targets_; }

 private:
  struct Staged {
    std::string target, temporary;
    bool targetExisted = false;
    int slot = -1;  // in the signal handler's table, or -1
  };
  void discard();

  std::string option_;
  std::vector<std::string> inputs_;
  std::vector<Staged> staged_;
  std::vector<std::string> targets_;
  bool createFolders_ = false;
};

}  // namespace unilight::core

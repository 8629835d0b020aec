#include "sweeps/runner/run_outputs.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "results_schema/durable_files.hpp"

namespace rs::runner {
namespace {

namespace fs = std::filesystem;

std::string folder_of(const std::string& path) {
  const auto p = fs::path(path).parent_path();
  return p.empty() ? std::string(".") : p.string();
}

// A file this run will create or append to: its folder exists and is writable, and the name is not
// a folder or a link to nowhere.
void check_output_path(const std::string& path, const std::string& what) {
  std::error_code ec;
  const std::string dir = folder_of(path);
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument(what + " '" + path + "': the folder '" + dir + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::invalid_argument(what + " '" + path + "': cannot write in '" + dir +
                                "': " + std::strerror(errno));
  const auto st = fs::symlink_status(path, ec);
  if (fs::is_directory(st)) throw std::invalid_argument(what + " '" + path + "' is a folder");
  if (fs::is_symlink(st) && !fs::exists(path, ec))
    throw std::invalid_argument(what + " '" + path + "' is a symbolic link to '" +
                                fs::read_symlink(path, ec).string() + "', which does not exist");
}

bool exists_at(const std::string& path) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}

struct Events {
  std::unique_ptr<std::FILE, FileCloser> file;
  std::string created;  // the path, when this run created it (removed again if the run cannot start)
};

Events open_events(const std::string& path) {
  Events e;
  if (path.empty()) return e;
  const bool existed = exists_at(path);
  e.file.reset(std::fopen(path.c_str(), "a"));
  if (!e.file) throw std::invalid_argument("cannot open events file '" + path + "': " + std::strerror(errno));
  if (!existed) e.created = path;
  return e;
}

// The position of case `id` along the case dims (row-major, as case ids run).
std::vector<std::size_t> unravel(std::size_t id, const std::vector<std::size_t>& shape) {
  std::vector<std::size_t> index(shape.size());
  for (std::size_t i = shape.size(); i-- > 0;) {
    index[i] = id % shape[i];
    id /= shape[i];
  }
  return index;
}

// "avx512f" from "oneTBB 2021.8; kernels avx512f; hdf5 1.10.8" (empty when not named).
std::string kernel_set(const std::string& libraries) {
  const std::string tag = "kernels ";
  const std::size_t at = libraries.find(tag);
  if (at == std::string::npos) return "";
  const std::size_t from = at + tag.size();
  return libraries.substr(from, libraries.find(';', from) - from);
}

// A resume runs the kernels' instruction set the cube was computed with where that matters (the
// free wake: README, "Reproducible results across machines"); elsewhere the bits are the same and
// it is only said.
void check_kernels(const OutputRequest& req, const std::string& cube_libraries,
                   std::vector<std::string>& notes) {
  const std::string was = kernel_set(cube_libraries), now = kernel_set(req.provenance.libraries);
  if (was.empty() || now.empty() || was == now) return;
  if (req.kernels_matter)
    throw std::invalid_argument(
        "cannot resume: '" + req.cube + "' was computed with the " + was +
        " kernels and this process runs the " + now +
        " ones; free-wake cases computed with the two differ by more than round-off (README, \"Reproducible "
        "results across machines\"): resume with ROTORSWEEP_SIMD=" +
        (was == "avx512f" ? "avx512" : "avx2") +
        " on a CPU that has that set, or move the cube aside to start over");
  notes.push_back("'" + req.cube + "' was computed with the " + was + " kernels and this run uses the " +
                  now + " ones: the same bits for its cases (no free wake)");
}

cube::CubeWriter create_cube(const OutputRequest& req, const std::string& run_id) {
  cube::Provenance prov = req.provenance;
  prov.run_id = run_id;
  return cube::CubeWriter::create(req.cube, req.schema, prov);
}

}  // namespace

std::string resolve_output_path(const std::string& cube) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(cube, ec)) && fs::exists(cube, ec)) {
    const auto real = fs::canonical(cube, ec);
    if (!ec) return real.string();
  }
  return cube;
}

std::string new_run_id() {
  std::random_device rd;
  const unsigned long long v = (static_cast<unsigned long long>(rd()) << 32) ^ rd();
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", v);
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

RunOutputs open_outputs(const OutputRequest& req) {
  check_output_path(req.cube, "cube");
  if (!req.events.empty()) check_output_path(req.events, "events file");
  const std::string journal_path = req.cube + ".journal";
  check_output_path(journal_path, "journal");

  OutputLock lock = OutputLock::acquire(req.cube, req.cmdline);
  // Under the lock: a leftover of a creation that was killed half-way is nobody's.
  ::unlink((req.cube + ".creating").c_str());
  const bool have_journal = exists_at(journal_path);
  const bool have_cube = exists_at(req.cube);
  // CUBE.lock can be deleted under a running writer (a cleanup script); the writer's journal lock
  // still tells.
  if (have_journal && Journal::locked_by_another(journal_path))
    throw std::invalid_argument("'" + req.cube + "' is in use by another process, which holds its journal '" +
                                journal_path + "' (and its lock file " + OutputLock::lock_path(req.cube) +
                                " was removed): one rotorsweep run writes a cube at a time");
  if (!req.continuing && (have_journal || have_cube))
    throw std::invalid_argument("'" + (have_cube ? req.cube : journal_path) +
                                "' already exists: use --resume to continue it, or remove it");
  if (req.continuing && have_cube && !have_journal)
    throw std::invalid_argument("cannot resume '" + req.cube + "': its journal '" + journal_path +
                                "' is missing, so nothing in it counts as committed; write to a new cube, or "
                                "remove this one to start over");

  Events events = open_events(req.events);
  std::vector<std::string> notes;
  try {
    if (!have_journal) {
      // A new run (or a resume with nothing to resume: the same command serves a first submission
      // and its requeue).
      if (req.continuing) notes.push_back("nothing to resume at '" + req.cube + "': starting a new run");
      const JournalHeader header{req.provenance.plan_fingerprint, new_run_id(), req.plan_size};
      Journal journal = Journal::create(journal_path, header);
      try {
        cube::CubeWriter writer = create_cube(req, header.run);
        return RunOutputs{
            std::move(lock), std::move(journal), std::move(writer), {}, std::move(events.file), notes};
      } catch (...) {
        ::unlink(journal_path.c_str());
        throw;
      }
    }

    JournalContents found = Journal::read(journal_path, req.plan_size);
    if (found.header && found.header->plan != req.provenance.plan_fingerprint)
      throw std::invalid_argument("cannot resume: '" + journal_path +
                                  "' belongs to another plan (fingerprint " + found.header->plan +
                                  ", this spec gives " + req.provenance.plan_fingerprint +
                                  "): " + req.plan_inputs + " changed since the run began");
    if (have_cube) {
      std::optional<cube::CubeWriter> opened;
      try {
        opened.emplace(cube::CubeWriter::open(req.cube));
      } catch (const cube::CubeIoError&) {
        throw;
      } catch (const std::runtime_error& e) {
        if (!found.committed.empty())
          throw std::invalid_argument(std::string(e.what()) + "; its journal commits " +
                                      std::to_string(found.committed.size()) +
                                      " cases: move the cube aside and resume to compute them again");
        // Never committed a case (killed while it was being created by an older version): start over.
        notes.push_back("'" + req.cube + "' never committed a case and is not a readable cube: started over");
        ::unlink(req.cube.c_str());
      }
      if (opened) {
        cube::CubeWriter& writer = *opened;
        if (writer.plan_fingerprint() != req.provenance.plan_fingerprint)
          throw std::invalid_argument("cannot resume: '" + req.cube + "' was written for another plan");
        JournalHeader header =
            found.header.value_or(JournalHeader{req.provenance.plan_fingerprint, writer.run_id(), 0});
        header.cases = req.plan_size;
        if (writer.run_id() != header.run)
          throw std::invalid_argument("cannot resume: '" + req.cube + "' is not the cube of '" +
                                      journal_path + "' (run " +
                                      (writer.run_id().empty() ? "?" : writer.run_id()) +
                                      ", the journal's run " + (header.run.empty() ? "?" : header.run) +
                                      "): put its own cube back, or remove both to start over");
        check_kernels(req, writer.libraries(), notes);
        // A case counts as done only where the cube holds the status the journal committed.
        const std::vector<std::int8_t> status = writer.case_status();
        std::unordered_map<std::size_t, int> done;
        std::size_t lost = 0;
        for (const auto& [id, st] : found.committed) {
          if (id >= status.size() || status[id] != st)
            ++lost;
          else if (!(req.rerun_failed && st != cube::kStatusOk))
            done.emplace(id, st);
        }
        // What is not kept goes back to pending before anything is computed, so that a status other
        // than pending keeps meaning "values whole" while a case is written again.
        std::vector<bool> keep(status.size(), false);
        for (const auto& [id, st] : done) keep[id] = true;
        writer.clear_strings_except(keep);
        std::vector<std::size_t> grid;
        for (const auto& c : writer.schema().case_dims)
          for (const auto& d : writer.schema().dimensions)
            if (d.name == c) grid.push_back(d.length());
        for (std::size_t id = 0; id < status.size(); ++id)
          if (!keep[id] && status[id] != cube::kStatusPending)
            writer.write_status(unravel(id, grid), cube::kStatusPending);
        writer.sync();
        if (lost)
          notes.push_back(std::to_string(lost) + " of the " + std::to_string(found.committed.size()) +
                          " cases the journal commits are not in '" + req.cube +
                          "' (an older copy?): computing them again");
        Journal journal = Journal::rewrite(journal_path, header, done);
        return RunOutputs{std::move(lock), std::move(journal),     std::move(writer),
                          std::move(done), std::move(events.file), notes};
      }
    }
    // The cube is gone (or was never whole): every case is computed again, into a new cube.
    if (!found.committed.empty())
      notes.push_back("'" + req.cube + "' is missing: computing its " +
                      std::to_string(found.committed.size()) + " committed cases again");
    const JournalHeader header{req.provenance.plan_fingerprint, new_run_id(), req.plan_size};
    Journal journal = Journal::rewrite(journal_path, header, {});
    cube::CubeWriter writer = create_cube(req, header.run);
    return RunOutputs{
        std::move(lock), std::move(journal), std::move(writer), {}, std::move(events.file), notes};
  } catch (...) {
    events.file.reset();
    if (!events.created.empty()) ::unlink(events.created.c_str());
    throw;
  }
}

}  // namespace rs::runner

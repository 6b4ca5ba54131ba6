// CGAL's mesher driven one point at a time (Delaunay_mesher_2::step_by_step_refine_mesh),
// so that the same budgets as drlab's engines apply: CGAL's own refine_mesh() can spin
// forever for shape bounds above about 33.5°, and a run must always end with a status.
//
// Criteria: Delaunay_mesh_size_criteria_2(B, S) with B = sin²κ (CGAL's default 0.125 is
// κ ≈ 20.7°) and S = --max-edge (CGAL's size bound is on edge length; 0 means none).
// --max-area has no CGAL counterpart here and is refused rather than silently ignored.
// Hole seeds are passed as CGAL seeds with mark = false (their components are not meshed).
//
// The peer is a black box run in a child process (run_cgal below): CGAL's mesher crashes
// inside its own code on some valid inputs (SIGSEGV, SIGFPE) and can spend unbounded time
// in one step, and none of that may take drlab down or outlast the budget. The child meshes
// under an address-space limit (setrlimit RLIMIT_AS, EngineOptions::peer_memory_bytes) and
// sends the mesh and report back through a pipe; the parent waits at most the time budget
// plus kPeerGraceS, kills the child on overrun, and turns a signal, an exception, an exit
// without a result or an overrun into RunStatus::PeerFailed with the reason in
// engine_report (status_detail; peer: signal, exit_code, elapsed_s). docs/run-json.md.
#include "engine/engines/cgal/cgal_engine.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>

#include "engine/core/interrupt.h"
#include "engine/kernel/constructions.h"

namespace drlab::engines {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;
}  // namespace

// CGAL's mesher in this process: what the child runs. The time budget counts from the
// start of setup (inserting the constraints and init() are part of the run).
static EngineRun run_cgal_here(const Pslg& input, const EngineOptions& o) {
  EngineRun run;
  const auto t0 = std::chrono::steady_clock::now();
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles;
  handles.reserve(input.points.size());
  for (const Point2& p : input.points) handles.push_back(cdt.insert(K::Point_2(p.x, p.y)));
  for (const Segment& s : input.segments) cdt.insert_constraint(handles[s.a], handles[s.b]);
  const double s = std::sin(kernel::radians(o.min_angle_deg));
  Mesher mesher(cdt, Criteria(s * s, o.max_edge));
  std::vector<K::Point_2> seeds;
  for (const Point2& h : input.holes) seeds.emplace_back(h.x, h.y);
  mesher.set_seeds(seeds.begin(), seeds.end(), false);
  mesher.init(false);  // mark the domain from the seeds (and the exterior from infinity)
  const double t_init = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const std::size_t start_vertices = cdt.number_of_vertices();
  run.status = RunStatus::Ok;
  std::uint64_t steps = 0;
  double next_progress = o.progress_interval_s;
  while (!mesher.is_refinement_done()) {
    if (interrupt_requested()) {
      run.status = RunStatus::Interrupted;
      run.report["status_detail"] = "interrupted by signal " + std::to_string(interrupt_signal());
      break;
    }
    if (cdt.number_of_vertices() - start_vertices >= o.max_steiner) {
      run.status = RunStatus::BudgetExhausted;
      run.report["status_detail"] = "Steiner point limit reached";
      break;
    }
    if ((steps & 63) == 0) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.time_limit_s) {
        run.status = RunStatus::BudgetExhausted;
        run.report["status_detail"] = "time limit reached";
        break;
      }
      if (o.progress != nullptr && t >= next_progress) {
        *o.progress << "cgal: " << static_cast<long long>(t) << " s, step " << steps << ", "
                    << cdt.number_of_vertices() << " vertices\n"
                    << std::flush;
        next_progress = t + o.progress_interval_s;
      }
    }
    mesher.step_by_step_refine_mesh();
    ++steps;
  }
  const double t_refine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  // Output: input vertices keep their ids, CGAL's new vertices follow in its iteration order.
  std::map<CDT::Vertex_handle, Index> id;
  for (Index i = 0; i < handles.size(); ++i) id.emplace(handles[i], i);
  run.mesh.points = input.points;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (id.emplace(v, static_cast<Index>(run.mesh.points.size())).second) {
      run.mesh.points.push_back({v->point().x(), v->point().y()});
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!o.whole_hull && !f->is_in_domain()) continue;
    TriMesh::Triangle t;
    for (int i = 0; i < 3; ++i) t.v[i] = id.at(f->vertex(i));
    run.mesh.triangles.push_back(t);
  }
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    if (!cdt.is_constrained(*e)) continue;
    // As for drlab's engines (Triangulation::to_mesh): a constrained edge with the domain on
    // neither side is not an output segment.
    const auto in_domain = [&](CDT::Face_handle f) { return !cdt.is_infinite(f) && f->is_in_domain(); };
    if (!o.whole_hull && !in_domain(e->first) && !in_domain(e->first->neighbor(e->second))) continue;
    const Index a = id.at(e->first->vertex(CDT::cw(e->second)));
    const Index b = id.at(e->first->vertex(CDT::ccw(e->second)));
    run.mesh.segments.push_back({std::min(a, b), std::max(a, b), 0});
  }
  std::sort(run.mesh.segments.begin(), run.mesh.segments.end(),
            [](const Segment& x, const Segment& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  run.mesh.has_segment_markers = true;
  run.mesh.first_index = input.first_index;
  run.report["steiner_points"] = run.mesh.points.size() - input.points.size();
  run.report["steps"] = steps;
  run.report["criteria"] = {{"shape_bound_B", s * s}, {"size_bound", o.max_edge}};
  run.report["timings_s"] = {{"setup", t_init}, {"refine", t_refine}};
  return run;
}

// ---------------------------------------------------------------------------------------
// The child process and the pipe
// ---------------------------------------------------------------------------------------

namespace {

// The child's message: a tag, then either the run or an exception's text.
enum class PeerMessage : std::uint8_t { Run = 1, Exception = 2, OutOfMemory = 3 };

class Writer {
 public:
  void bytes(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  template <class T>
  void value(const T& v) { bytes(&v, sizeof v); }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  // Writes everything to fd; false when the parent is gone.
  bool send(int fd) const {
    const char* p = buf_.data();
    std::size_t left = buf_.size();
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    return true;
  }

 private:
  std::string buf_;
};

class Reader {
 public:
  explicit Reader(const std::string& buf) : buf_(buf) {}
  bool bytes(void* p, std::size_t n) {
    if (buf_.size() - pos_ < n) return false;
    std::memcpy(p, buf_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  template <class T>
  bool value(T& v) { return bytes(&v, sizeof v); }
  bool text(std::string& s) {
    std::uint64_t n = 0;
    if (!value(n) || buf_.size() - pos_ < n) return false;
    s.assign(buf_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  template <class T>
  bool array(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!value(n) || (buf_.size() - pos_) / sizeof(T) < n) return false;
    v.resize(n);
    return bytes(v.data(), n * sizeof(T));
  }
  [[nodiscard]] bool at_end() const { return pos_ == buf_.size(); }

 private:
  const std::string& buf_;
  std::size_t pos_ = 0;
};

template <class T>
void write_array(Writer& w, const std::vector<T>& v) {
  w.value<std::uint64_t>(v.size());
  w.bytes(v.data(), v.size() * sizeof(T));
}

// This process's virtual size (the first field of /proc/self/statm, in pages).
std::uint64_t address_space_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long long pages = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

// The child's progress lines go through a second pipe to the parent, which writes them to
// the caller's stream (a std::ostringstream in a test lives in the parent only).
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) {}

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::streamsize done = 0;
    while (done < n) {
      const ssize_t k = ::write(fd_, s + done, static_cast<std::size_t>(n - done));
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) return done;
      done += k;
    }
    return done;
  }
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }

 private:
  int fd_;
};

[[noreturn]] void child_main(int fd, int progress_fd, const Pslg& input, EngineOptions o) {
  Writer w;
  FdBuffer progress_buffer(progress_fd);
  std::ostream progress(&progress_buffer);
  if (o.progress != nullptr) o.progress = &progress;
  try {
    // The limit is on growth: the address space the child inherited (large under
    // AddressSanitizer, whose shadow memory is reserved at start) plus peer_memory_bytes.
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(address_space_bytes() + o.peer_memory_bytes);
    ::setrlimit(RLIMIT_AS, &limit);
    const EngineRun run = run_cgal_here(input, o);
    w.value(PeerMessage::Run);
    w.value(static_cast<std::uint8_t>(run.status));
    w.text(run.report.dump());
    write_array(w, run.mesh.points);
    write_array(w, run.mesh.triangles);
    write_array(w, run.mesh.segments);
    w.value<std::uint8_t>(run.mesh.has_segment_markers ? 1 : 0);
    w.value<std::int32_t>(run.mesh.first_index);
  } catch (const std::bad_alloc&) {
    w = Writer();
    w.value(PeerMessage::OutOfMemory);
    w.text("std::bad_alloc");
  } catch (const std::exception& e) {
    w = Writer();
    w.value(PeerMessage::Exception);
    w.text(e.what());
  } catch (...) {
    w = Writer();
    w.value(PeerMessage::Exception);
    w.text("an exception that is not a std::exception");
  }
  const bool sent = w.send(fd);
  ::close(fd);
  ::close(progress_fd);
  ::_exit(sent ? 0 : 1);  // no destructors, no atexit handlers: they belong to the parent
}

std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev != nullptr ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

EngineRun peer_failed(const std::string& detail, const nlohmann::json& peer) {
  EngineRun run;
  run.status = RunStatus::PeerFailed;
  run.report["status_detail"] = detail;
  run.report["peer"] = peer;
  return run;
}

std::string megabytes(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

EngineRun run_cgal(const Pslg& input, const EngineOptions& o) {
  if (o.max_area > 0) throw std::invalid_argument("engine cgal: --max-area is not supported (use --max-edge)");
  int fds[2], progress_fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("engine cgal: pipe: ") + std::strerror(errno));
  if (::pipe2(progress_fds, O_CLOEXEC) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error("engine cgal: pipe: " + why);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string why = std::strerror(errno);
    for (int f : {fds[0], fds[1], progress_fds[0], progress_fds[1]}) ::close(f);
    throw std::runtime_error("engine cgal: fork: " + why);
  }
  if (pid == 0) {
    ::close(fds[0]);
    ::close(progress_fds[0]);
    keep_interrupt_handlers();
    child_main(fds[1], progress_fds[1], input, o);
  }
  ::close(fds[1]);
  ::close(progress_fds[1]);
  // Read until the child closes the pipe or the budget (plus the grace) is over.
  const double allowed_s = o.time_limit_s + kPeerGraceS;
  std::string received;
  bool overrun = false;
  bool progress_open = true;
  std::vector<char> chunk(1 << 16);
  bool interrupt_forwarded = false;
  for (;;) {
    // A stop asked of this process (engine/core/interrupt.h) is asked of the peer, which then
    // ends at its next step and sends the mesh so far.
    if (interrupt_requested() && !interrupt_forwarded) {
      ::kill(pid, interrupt_signal());
      interrupt_forwarded = true;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed >= allowed_s) {
      overrun = true;
      break;
    }
    pollfd p[2] = {{fds[0], POLLIN, 0}, {progress_open ? progress_fds[0] : -1, POLLIN, 0}};
    const double wait_ms = std::min((allowed_s - elapsed) * 1000.0 + 1.0, 1000.0);
    const int ready = ::poll(p, 2, static_cast<int>(wait_ms));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    if (progress_open && (p[1].revents & (POLLIN | POLLHUP)) != 0) {
      const ssize_t n = ::read(progress_fds[0], chunk.data(), chunk.size());
      if (n > 0 && o.progress != nullptr) {
        o.progress->write(chunk.data(), n);
        o.progress->flush();
      }
      if (n == 0) progress_open = false;
    }
    if ((p[0].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    const ssize_t n = ::read(fds[0], chunk.data(), chunk.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child is done (or died)
    received.append(chunk.data(), static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (overrun) ::kill(pid, SIGKILL);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  // Progress written just before the child ended (it is gone: the reads end at EOF).
  for (ssize_t n; progress_open && (n = ::read(progress_fds[0], chunk.data(), chunk.size())) > 0;) {
    if (o.progress != nullptr) o.progress->write(chunk.data(), n);
  }
  ::close(progress_fds[0]);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json peer = {{"signal", nullptr}, {"exit_code", nullptr}, {"elapsed_s", elapsed},
                         {"memory_limit_bytes", o.peer_memory_bytes}};
  if (WIFSIGNALED(wstatus)) peer["signal"] = signal_name(WTERMSIG(wstatus));
  if (WIFEXITED(wstatus)) peer["exit_code"] = WEXITSTATUS(wstatus);
  if (overrun) {
    return peer_failed("CGAL's mesher did not finish within the time limit of " + std::to_string(o.time_limit_s) +
                           " s plus a grace of " + std::to_string(kPeerGraceS) + " s and was killed",
                       peer);
  }
  if (WIFSIGNALED(wstatus)) {
    return peer_failed("CGAL's mesher was terminated by " + peer["signal"].get<std::string>(), peer);
  }
  Reader r(received);
  PeerMessage tag{};
  if (!r.value(tag)) {
    return peer_failed("CGAL's mesher exited with status " + std::to_string(WEXITSTATUS(wstatus)) +
                           " without sending a result",
                       peer);
  }
  if (tag == PeerMessage::OutOfMemory || tag == PeerMessage::Exception) {
    std::string what;
    r.text(what);
    if (tag == PeerMessage::OutOfMemory) {
      return peer_failed("CGAL's mesher ran out of memory under the peer's address-space limit of " +
                             megabytes(o.peer_memory_bytes) + " (" + what + ")",
                         peer);
    }
    return peer_failed("CGAL's mesher threw: " + what, peer);
  }
  EngineRun run;
  std::uint8_t status = 0, markers = 0;
  std::string report;
  std::int32_t first_index = 0;
  const bool complete = tag == PeerMessage::Run && r.value(status) && r.text(report) && r.array(run.mesh.points) &&
                        r.array(run.mesh.triangles) && r.array(run.mesh.segments) && r.value(markers) &&
                        r.value(first_index) && r.at_end() && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 &&
                        (status <= static_cast<std::uint8_t>(RunStatus::PrecisionFloor) ||
                         status == static_cast<std::uint8_t>(RunStatus::Interrupted));
  if (!complete) return peer_failed("CGAL's mesher sent an incomplete result", peer);
  // The peer is a black box: what it sent is checked before anything is written from it
  // (issue 26: with --max-edge 0.5 a non-finite vertex reached write_node, exit 3). A mesh
  // that cannot be written as a mesh is the peer's failure, not drlab's.
  for (std::size_t v = 0; v < run.mesh.points.size(); ++v) {
    const Point2& q = run.mesh.points[v];
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
      return peer_failed("CGAL's mesher returned vertex " + std::to_string(v) + " with a non-finite coordinate", peer);
    }
  }
  const auto bad_index = [&](Index i) { return i >= run.mesh.points.size(); };
  for (const auto& t : run.mesh.triangles) {
    if (bad_index(t.v[0]) || bad_index(t.v[1]) || bad_index(t.v[2])) {
      return peer_failed("CGAL's mesher returned a triangle with a vertex index out of range", peer);
    }
  }
  for (const auto& sg : run.mesh.segments) {
    if (bad_index(sg.a) || bad_index(sg.b)) {
      return peer_failed("CGAL's mesher returned a segment with a vertex index out of range", peer);
    }
  }
  run.status = static_cast<RunStatus>(status);
  run.report = nlohmann::json::parse(report, nullptr, /*allow_exceptions=*/false);
  if (!run.report.is_object()) return peer_failed("CGAL's mesher sent a report that is not a JSON object", peer);
  run.report["timings_s"]["peer_process"] = elapsed;
  run.mesh.has_segment_markers = markers != 0;
  run.mesh.first_index = first_index;
  return run;
}

}  // namespace drlab::engines

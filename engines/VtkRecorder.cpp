#include "engines/VtkRecorder.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/StateIO.hpp"
#include "engines/HertzValidity.hpp"
#include "engines/VtkErrors.hpp"
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <utility>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

namespace spall {
namespace fs = std::filesystem;

namespace {

// What one frame needs, copied on the simulation thread. Only plain copies happen there; sorting
// by id and derived fields (displacement, damage, strain) are computed on the writer task.
struct Snapshot {
  std::int64_t step = 0;
  double time = 0;
  std::size_t frame = 0;
  std::vector<Vec3> x, v, f, x0;
  std::vector<double> r;
  std::vector<double> overlap; // largest current Hertz overlap / R* per body; empty without Hertz
  std::vector<std::int32_t> material;
  std::vector<std::uint8_t> blocked;
  std::vector<GroupId> group;
  std::vector<BodyId> id;
  std::vector<Index> bi, bj; // always copied: damage needs them even when bonds are not written
  std::vector<std::uint8_t> intact;
  BondLengths b0;
  std::vector<std::int64_t> breakStep;
};

// An uninitialised VTK array of n tuples; the writer fills it in place through GetPointer, so a
// frame is held once in VTK form and not also in intermediate vectors.
template <class A> vtkSmartPointer<A> newArray(const char* name, int comps, std::size_t n) {
  auto a = vtkSmartPointer<A>::New();
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

// Appended raw binary with the chosen compressor; written under a temporary name and renamed,
// so a frame that exists is complete.
void writeVtp(vtkPolyData* pd, const std::string& path, const std::string& compression) {
  const std::string tmp = temporaryPath(path);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(pd);
  w->SetDataModeToAppended();
  w->SetEncodeAppendedData(0); // the default is base64 (+33 %)
  if (compression == "zlib")
    w->SetCompressorTypeToZLib();
  else if (compression == "lz4")
    w->SetCompressorTypeToLZ4();
  else
    w->SetCompressorTypeToNone();
  w->SetHeaderTypeToUInt64(); // UInt32 headers fail on blocks > 4 GiB
  std::error_code ec;
  takeVtkError();
  if (w->Write() != 1 || w->GetErrorCode() != 0) {
    fs::remove(tmp, ec);
    // The writer's error code says more than the pipeline's generic failure message.
    const unsigned long code = w->GetErrorCode();
    const std::string why = code == vtkErrorCode::OutOfDiskSpaceError ? "disk full"
                            : code != 0 ? vtkErrorCode::GetStringFromErrorCode(code)
                                        : takeVtkError();
    throw ConfigError("cannot write '" + path +
                      "': " + (why.empty() ? "disk full or directory not writable?" : why));
  }
  fs::rename(tmp, path, ec);
  if (ec) throw ConfigError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  noteCommitted(path);
}

void addFieldData(vtkPolyData* pd, const Snapshot& s) {
  auto time = newArray<vtkDoubleArray>("time", 1, 1);
  auto step = newArray<vtkTypeInt64Array>("step", 1, 1);
  time->SetValue(0, s.time);
  step->SetValue(0, s.step);
  pd->GetFieldData()->AddArray(time);
  pd->GetFieldData()->AddArray(step);
}

std::string pvdText(const std::vector<std::pair<double, std::string>>& entries) {
  std::string t = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
                  "byte_order=\"LittleEndian\">\n<Collection>\n";
  char buf[64];
  for (const auto& [time, file] : entries) {
    std::snprintf(buf, sizeof buf, "%.17g", time);
    t += "  <DataSet timestep=\"" + std::string(buf) + "\" group=\"\" part=\"0\" file=\"" + file +
         "\"/>\n";
  }
  return t + "</Collection>\n</VTKFile>\n";
}

} // namespace

struct VtkRecorder::Impl {
  Snapshot snap;
  // Writes run in their own one-thread arena: a task spawned into the simulation's arena could be
  // picked up by the simulation thread itself while it waits inside a parallel_for (stalling the
  // step for the whole write), and with --threads 1 would only run at the next wait. Enqueued
  // arena tasks always get a thread of their own (TBB's mandatory concurrency).
  tbb::task_arena arena{1, 0};
  tbb::task_group tasks;
  fs::path root;                      // the run directory
  std::string particlesPvd, bondsPvd; // file names; a labelled copy's carry its label
  std::vector<std::uint8_t> groups;   // by GroupId: the bodies written (vtk_recorder.groups)
  std::vector<std::pair<double, std::string>> pvdP, pvdB; // touched only by the writer task
  std::atomic<bool> failed{false};
  std::exception_ptr error; // set by the task before `failed`

  void write(BondMode mode, const std::string& dir, const std::string& compression);
  // Waits for the write in flight and rethrows its error on the simulation thread.
  void drain() {
    tasks.wait();
    if (failed.exchange(false)) std::rethrow_exception(std::exchange(error, nullptr));
  }
};

void VtkRecorder::Impl::write(BondMode mode, const std::string& dir,
                              const std::string& compression) {
  const Snapshot& s = snap;
  // The bodies of the written groups, ordered by id (array order is arbitrary); rank maps array
  // index -> point, -1 for a body not written.
  std::vector<Index> order;
  for (std::size_t k = 0; k < s.x.size(); ++k)
    if (groups[s.group[k]]) order.push_back(static_cast<Index>(k));
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return s.id[a] < s.id[b]; });
  const std::size_t n = order.size();
  std::vector<vtkIdType> rank(s.x.size(), -1);
  for (std::size_t k = 0; k < n; ++k) rank[order[k]] = static_cast<vtkIdType>(k);

  std::vector<std::uint32_t> bondsOf(s.x.size(), 0), brokenOf(s.x.size(), 0);
  for (std::size_t b = 0; b < s.bi.size(); ++b)
    for (Index e : {s.bi[b], s.bj[b]}) ++bondsOf[e], brokenOf[e] += !s.intact[b];

  auto pts = newArray<vtkDoubleArray>("Points", 3, n); // double precision points
  auto vel = newArray<vtkDoubleArray>("velocity", 3, n);
  auto disp = newArray<vtkDoubleArray>("displacement", 3, n);
  auto force = newArray<vtkDoubleArray>("force", 3, n);
  auto radius = newArray<vtkDoubleArray>("radius", 1, n);
  auto damage = newArray<vtkDoubleArray>("damage", 1, n);
  auto id = newArray<vtkTypeInt64Array>("id", 1, n);
  auto conn = newArray<vtkTypeInt64Array>("connectivity", 1, n);
  auto material = newArray<vtkIntArray>("material", 1, n);
  auto group = newArray<vtkUnsignedCharArray>("group", 1, n);
  auto fixed = newArray<vtkUnsignedCharArray>("fixed", 1, n);
  auto overlap =
      newArray<vtkDoubleArray>("hertz_overlap_over_r_star", 1, s.overlap.empty() ? 0 : n);
  for (std::size_t k = 0; k < n; ++k) {
    const Index a = order[k];
    for (int c = 0; c < 3; ++c) {
      pts->GetPointer(0)[3 * k + c] = s.x[a][c];
      vel->GetPointer(0)[3 * k + c] = s.v[a][c];
      disp->GetPointer(0)[3 * k + c] = s.x[a][c] - s.x0[a][c];
      force->GetPointer(0)[3 * k + c] = s.f[a][c];
    }
    radius->GetPointer(0)[k] = s.r[a];
    damage->GetPointer(0)[k] = bondsOf[a] ? double(brokenOf[a]) / bondsOf[a] : 0.0;
    id->GetPointer(0)[k] = s.id[a];
    conn->GetPointer(0)[k] = static_cast<vtkTypeInt64>(k);
    material->GetPointer(0)[k] = s.material[a];
    group->GetPointer(0)[k] = s.group[a]; // GroupId: [groups] order, summary.json body_groups
    fixed->GetPointer(0)[k] = s.blocked[a] == kBlockAll;
    if (!s.overlap.empty()) overlap->GetPointer(0)[k] = s.overlap[a];
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(pts);

  char name[64];
  std::snprintf(name, sizeof name, "particles_%06zu.vtp", s.frame);
  {
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points);
    auto verts = vtkSmartPointer<vtkCellArray>::New(); // a vertex per particle: ParaView shows them
    verts->SetData(1, conn);
    pd->SetVerts(verts);
    for (vtkDataArray* arr : std::initializer_list<vtkDataArray*>{id, radius, vel, disp, force,
                                                                  damage, material, group, fixed})
      pd->GetPointData()->AddArray(arr);
    if (!s.overlap.empty()) pd->GetPointData()->AddArray(overlap);
    addFieldData(pd, s);
    writeVtp(pd, (root / dir / name).string(), compression);
  }
  // The .pvd is rewritten only after its frame exists, so it is always valid and complete.
  pvdP.emplace_back(s.time, dir + "/" + name);
  writeFileAtomically((root / particlesPvd).string(), pvdText(pvdP));
  if (mode == BondMode::None) return;

  // Bonds between written bodies; with bonds = broken, the broken ones only.
  auto written = [&](std::size_t b) {
    return rank[s.bi[b]] >= 0 && rank[s.bj[b]] >= 0 && (mode == BondMode::All || !s.intact[b]);
  };
  std::size_t nb = 0;
  for (std::size_t b = 0; b < s.bi.size(); ++b) nb += written(b);
  auto lines = newArray<vtkTypeInt64Array>("connectivity", 1, 2 * nb);
  auto strain = newArray<vtkDoubleArray>("strain", 1, nb);
  auto intact = newArray<vtkUnsignedCharArray>("intact", 1, nb);
  auto breakStep = newArray<vtkTypeInt64Array>("break_step", 1, nb);
  std::size_t l = 0;
  for (std::size_t b = 0; b < s.bi.size(); ++b) {
    if (!written(b)) continue;
    lines->GetPointer(0)[2 * l] = rank[s.bi[b]];
    lines->GetPointer(0)[2 * l + 1] = rank[s.bj[b]];
    const double len = (s.x[s.bj[b]] - s.x[s.bi[b]]).norm();
    strain->GetPointer(0)[l] = s.b0[b] > 0 ? (len - s.b0[b]) / s.b0[b] : 0.0;
    intact->GetPointer(0)[l] = s.intact[b];
    breakStep->GetPointer(0)[l] = s.breakStep[b];
    ++l;
  }
  std::snprintf(name, sizeof name, "bonds_%06zu.vtp", s.frame);
  {
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points); // same points, same order as the particle file
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(2, lines);
    pd->SetLines(cells);
    pd->GetCellData()->AddArray(strain);
    pd->GetCellData()->AddArray(intact);
    pd->GetCellData()->AddArray(breakStep);
    addFieldData(pd, s);
    writeVtp(pd, (root / dir / name).string(), compression);
  }
  pvdB.emplace_back(s.time, dir + "/" + name);
  writeFileAtomically((root / bondsPvd).string(), pvdText(pvdB));
}

VtkRecorder::VtkRecorder(Params& p)
    : PeriodicRecorder(p, 1000,
                       "VTK frames (frames are also written at setup and at the end of "
                       "the run)"),
      impl_(std::make_unique<Impl>()) {
  captureVtkErrors();
  dir_ = p.text("dir", p.section() == "vtk_recorder" ? "vtk" : p.section(),
                "subdirectory of the run directory for the .vtp frames (particles.pvd and "
                "bonds.pvd go in the run directory; a labelled copy's default directory and .pvd "
                "prefix are its label)");
  // The .pvd refers to frames by relative path inside an XML attribute.
  // It must stay inside the run directory, and another recorder's files must not be replaced.
  const fs::path rel = fs::path(dir_).lexically_normal();
  if (dir_.empty() || rel.is_absolute() || *rel.begin() == ".." || rel == "." ||
      dir_.find_first_of("\"&<>") != std::string::npos)
    p.fail("dir",
           "'" + dir_ + "' must be a sub-directory inside the run directory, without .. \" & < >");
  const std::string prefix = p.section() == "vtk_recorder" ? "" : p.section() + "_";
  impl_->particlesPvd = prefix + "particles.pvd";
  impl_->bondsPvd = prefix + "bonds.pvd";
  const auto b = p.choice("bonds", "all", {"all", "broken", "none"},
                          "bonds written as line cells: all, only broken ones, or no bond files");
  bonds_ = b == "all" ? BondMode::All : b == "broken" ? BondMode::Broken : BondMode::None;
  compression_ = p.choice("compression", "zlib", {"zlib", "lz4", "none"},
                          "compressor for the appended binary data (lz4: faster, larger)");
  impl_->groups =
      p.groupSet("groups", "all", "body groups written to the frames (bonds: those between them)");
}

VtkRecorder::~VtkRecorder() {
  // A task_group must not be destroyed with a task in flight. Errors surface in finish(); a
  // recorder destroyed without finish() (a run that already failed) drops them.
  try {
    impl_->tasks.wait();
  } catch (...) {
  }
}

void VtkRecorder::open(Scene& scene) {
  scene.bodies.requireAny(impl_->groups, label() + ".groups", "every frame would be empty");
  impl_->root = scene.outputDir;
  std::error_code ec;
  fs::create_directories(impl_->root / dir_, ec);
  if (ec)
    throw ConfigError("cannot create '" + (impl_->root / dir_).string() + "': " + ec.message() +
                      " (check the run directory and vtk_recorder.dir)");
}

void VtkRecorder::step(Scene& scene) {
  if (impl_->failed.load()) impl_->drain(); // surface a failed write now, not frames later
  PeriodicRecorder::step(scene);
}

void VtkRecorder::close(Scene&) {
  impl_->drain();
}

void VtkRecorder::saveState(StateWriter& w) const {
  impl_->drain(); // the writer task appends to the .pvd entries
  w.put(lastStep_, frames_, impl_->pvdP, impl_->pvdB);
}

void VtkRecorder::restoreState(StateReader& r) {
  impl_->drain();
  r.get(lastStep_, frames_, impl_->pvdP, impl_->pvdB);
  writeFileAtomically((impl_->root / "particles.pvd").string(), pvdText(impl_->pvdP));
  if (bonds_ != BondMode::None)
    writeFileAtomically((impl_->root / "bonds.pvd").string(), pvdText(impl_->pvdB));
}

void VtkRecorder::record(const Scene& scene) {
  impl_->drain(); // one write in flight at most: the snapshot buffer is reused
  Snapshot& s = impl_->snap;
  const Bodies& b = scene.bodies;
  const Bonds& bd = scene.bonds;
  s.step = scene.stepIndex, s.time = scene.time, s.frame = frames_;
  s.x = b.x, s.v = b.v, s.f = b.f, s.x0 = b.x0, s.r = b.r;
  s.material = b.material, s.blocked = b.blocked, s.group = b.group, s.id = b.id;
  s.bi = bd.i, s.bj = bd.j, s.intact = bd.intact;
  if (bonds_ != BondMode::None) {
    s.b0 = bd.b0;
    s.breakStep.assign(bd.size(), -1); // -1 while intact; the rupture log has each break's step
    for (std::size_t e = 0; e < scene.ruptures.size(); ++e)
      s.breakStep[scene.ruptures[e].bond] = scene.ruptures.step(e);
  }
  s.overlap.clear();
  if (scene.overlapMonitor.published) s.overlap = HertzValidity::perBody(scene); // docs/model.md §4
  ++frames_;
  impl_->arena.enqueue(
      impl_->tasks.defer([impl = impl_.get(), mode = bonds_, dir = dir_, comp = compression_] {
        try {
          impl->write(mode, dir, comp);
        } catch (...) { // rethrown on the simulation thread by drain()
          impl->error = std::current_exception();
          impl->failed.store(true);
        }
      }));
}

void VtkRecorder::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["vtk_frames"] = std::to_string(frames_);
}

SPALL_REGISTER_ENGINE(
    VtkRecorder, "vtk_recorder",
    "writes particles and bonds as .vtp frames with particles.pvd/bonds.pvd for ParaView");

} // namespace spall

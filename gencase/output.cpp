#include "gencase/output.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedShortArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace sph::gen {

namespace {

template <class Writer>
void write_atomically(Writer* w, const std::string& path) {
  std::string tmp = path + ".tmp";
  w->SetFileName(tmp.c_str());
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToLZ4();  // fast; 10 million particles in seconds
  if (w->Write() != 1) {
    std::filesystem::remove(tmp);
    fail(path, ": VTK writer failed");
  }
  std::filesystem::rename(tmp, path);
}

vtkNew<vtkFloatArray> vec3_array(const char* name, size_t n) {
  vtkNew<vtkFloatArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(vtkIdType(n));
  return a;
}

}  // namespace

void write_particles_vtu(const std::string& path, const ParticleArrays& pa) {
  const vtkIdType n = vtkIdType(pa.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkUnsignedIntArray> id;
  id->SetName("id");
  id->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> type;
  type->SetName("type");
  type->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedShortArray> mk;
  mk->SetName("mk");
  mk->SetNumberOfTuples(n);
  auto normal = vec3_array("normal", pa.size());
  auto vel = vec3_array("velocity", pa.size());
  vtkNew<vtkFloatArray> rho;
  rho->SetName("density");
  rho->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(n + 1);
  conn->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    pts->SetPoint(i, pa.pos[i].x, pa.pos[i].y, pa.pos[i].z);
    id->SetValue(i, pa.id[i]);
    type->SetValue(i, pa.type[i]);
    mk->SetValue(i, pa.mk[i]);
    Vec3f nv = pa.normal.empty() ? Vec3f{} : pa.normal[i];
    normal->SetTypedTuple(i, &nv.x);
    vel->SetTypedTuple(i, &pa.vel[i].x);
    rho->SetValue(i, pa.rho[i]);
    offsets->SetValue(i, i);
    conn->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  vtkNew<vtkUnstructuredGrid> ug;
  ug->SetPoints(pts);
  ug->SetCells(VTK_VERTEX, cells);
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{id, type, mk, normal, vel, rho}) ug->GetPointData()->AddArray(a);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(ug);
  write_atomically(w.Get(), path);
}

void write_normals_vtp(const std::string& path, const ParticleArrays& pa, const NormalsStats& stats) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  auto normal = vec3_array("normal", 0);
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("kind");  // 0 boundary particle, 1 ghost node x+2n, 2 wall particle next to fluid without normal
  vtkNew<vtkUnsignedShortArray> mk;
  mk->SetName("mk");
  vtkNew<vtkCellArray> verts, lines;
  auto add = [&](const Vec3d& p, const Vec3f& n, unsigned char k, uint16_t m) {
    vtkIdType id = pts->InsertNextPoint(p.x, p.y, p.z);
    normal->InsertNextTypedTuple(&n.x);
    kind->InsertNextValue(k);
    mk->InsertNextValue(m);
    verts->InsertNextCell(1, &id);
    return id;
  };
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa.type[i] == uint8_t(ParticleType::Fluid) || pa.normal.empty()) continue;
    const Vec3f& n = pa.normal[i];
    if (n == Vec3f{}) continue;
    vtkIdType a = add(pa.pos[i], n, 0, pa.mk[i]);
    vtkIdType b = add(pa.pos[i] + Vec3d(n) * 2.0, n, 1, pa.mk[i]);
    vtkIdType ab[2] = {a, b};
    lines->InsertNextCell(2, ab);
  }
  for (const auto& p : stats.missing_examples) add(p, Vec3f{}, 2, 0);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->GetPointData()->AddArray(normal);
  pd->GetPointData()->AddArray(kind);
  pd->GetPointData()->AddArray(mk);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(pd);
  write_atomically(w.Get(), path);
}

void write_particles_csv(const std::string& path, const ParticleArrays& pa) {
  AtomicFile f(path, false);
  auto& os = f.stream();
  os << "id,type,mk,x,y,z,nx,ny,nz\n";
  char buf[256];
  for (size_t i = 0; i < pa.size(); ++i) {
    Vec3f n = pa.normal.empty() ? Vec3f{} : pa.normal[i];
    int len = std::snprintf(buf, sizeof buf, "%u,%s,%u,%.12g,%.12g,%.12g,%.9g,%.9g,%.9g\n", pa.id[i],
                            to_string(ParticleType(pa.type[i])), unsigned(pa.mk[i]), pa.pos[i].x, pa.pos[i].y,
                            pa.pos[i].z, double(n.x), double(n.y), double(n.z));
    os.write(buf, len);
  }
  if (!os) fail(path, ": write failed");
  f.commit();
}

void print_summary(std::ostream& os, const GenCase& gc, const Generated& g) {
  const CaseDescription& cd = g.cd;
  const Constants& c = cd.constants;
  os << "gencase: " << gc.path << " -> " << cd.name << " (" << c.dim << "D)\n";
  os << "  dp " << c.dp << "  h " << c.h << "  c0 " << c.c0 << "  hswl " << c.hswl << "  B " << c.B << "  mass "
     << c.mass_fluid << "\n";
  const auto& p = cd.parameters;
  os << "  domain (" << p.domain_min.x << ", " << p.domain_min.y << ", " << p.domain_min.z << ") - (" << p.domain_max.x
     << ", " << p.domain_max.y << ", " << p.domain_max.z << ")\n";
  for (int a = 0; a < 2; ++a) {
    if (!(a == 0 ? p.periodic_x : p.periodic_y)) continue;
    const double L = p.domain_max[a] - p.domain_min[a];
    const Vec3d& inc = a == 0 ? p.periodic_x_inc : p.periodic_y_inc;
    os << "  periodic " << "xy"[a] << ": period " << L << " (" << L / c.dp << " dp)";
    if (inc != Vec3d{}) os << ", increments at re-entry (" << inc.x << ", " << inc.y << ", " << inc.z << ")";
    os << "\n";
  }
  os << "  " << std::left << std::setw(8) << "type" << std::right << std::setw(6) << "mk" << std::setw(8) << "local"
     << std::setw(12) << "particles";
  if (g.with_normals)
    os << std::setw(10) << "normals" << std::setw(9) << "far>2h" << std::setw(8) << "none" << std::setw(15) << "none_at_fluid";
  os << "\n";
  for (const auto& b : cd.mk_blocks) {
    os << "  " << std::left << std::setw(8) << to_string(b.type) << std::right << std::setw(6) << b.mk << std::setw(8)
       << b.local << std::setw(12) << b.count;
    if (g.with_normals && b.type != ParticleType::Fluid) {
      for (size_t s = 0; s < gc.slots.size(); ++s)
        if (!gc.slots[s].fluid && gc.slots[s].local == b.local && s < g.normals.per_slot.size()) {
          const auto& ps = g.normals.per_slot[s];
          os << std::setw(10) << ps.made << std::setw(9) << ps.far << std::setw(8) << ps.invalid << std::setw(15)
             << ps.missing_next_to_fluid;
        }
    }
    os << "\n";
  }
  os << "  total " << cd.particle_count << " (fixed " << cd.count_of(ParticleType::Fixed) << ", moving "
     << cd.count_of(ParticleType::Moving) << ", fluid " << cd.count_of(ParticleType::Fluid) << ")\n";
  if (g.with_normals) {
    uint64_t made = 0, miss = g.normals.missing_next_to_fluid();
    for (const auto& s : g.normals.per_slot) made += s.made;
    os << "  normals made " << made << " from the " << (g.normals.explicit_interface ? "explicit" : "automatic")
       << " interface; wall particles next to fluid without a normal: " << miss << "\n";
  }
}

}  // namespace sph::gen

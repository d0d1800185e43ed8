#include "vtkParticleMMCIFReader.h"

#include "ParticleAOAtomArrays.h"
#include "ParticleAOElementRadii.h"
#include "ParticleAOLineReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/SystemTools.hxx>

// gemmi 0.5 is header-only here (Debian's gemmi-dev); its CIF grammar is PEGTL's
// (tao-pegtl-dev), its gzip input zlib's. Only this file includes it (it takes ~20 s to build).
#include <gemmi/gz.hpp>
#include <gemmi/mmread.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <initializer_list>
#include <string>

using particleao::ParseError;

struct vtkParticleMMCIFReader::Internals
{
  gemmi::Structure Structure; // the last scan's parse; each frame is one of its models
};

vtkStandardNewMacro(vtkParticleMMCIFReader);

vtkParticleMMCIFReader::vtkParticleMMCIFReader()
  : Impl(new Internals)
{
}

vtkParticleMMCIFReader::~vtkParticleMMCIFReader() = default;

namespace
{
const char* const Expected = "expected a PDBx/mmCIF file (a data_ block with an _atom_site loop)";

std::size_t CountAtoms(const gemmi::Model& model)
{
  std::size_t n = 0;
  for (const auto& chain : model.chains)
  {
    for (const auto& residue : chain.residues)
    {
      n += residue.atoms.size();
    }
  }
  return n;
}
}

bool vtkParticleMMCIFReader::ScanFile(const std::string& fileName)
{
  auto& structure = this->Impl->Structure;
  structure = gemmi::Structure();
  if (fileName.empty())
  {
    throw ParseError("no file name; expected the name of a PDBx/mmCIF file", true);
  }
  if (!vtksys::SystemTools::FileExists(fileName, /*isFile=*/true))
  {
    throw ParseError(fileName + ": cannot open the file; expected a readable PDBx/mmCIF file", true);
  }
  try
  {
    // Gzip is recognised by the name (.gz), as gemmi does; the format is mmCIF whatever the
    // extension before it (.cif, .pdbx, .mmcif).
    structure = gemmi::read_structure(gemmi::MaybeGzipped(fileName), gemmi::CoorFormat::Mmcif);
  }
  catch (const std::exception& e)
  {
    // gemmi's messages name the file and, for syntax errors, "line:column:".
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' '); // one line (gemmi's gzip message has two)
    if (what.find(fileName) == std::string::npos)
    {
      what = fileName + ": " + what;
    }
    throw ParseError(what + "; " + Expected);
  }
  std::size_t atoms = 0;
  for (std::size_t m = 0; m < structure.models.size(); ++m)
  {
    atoms += CountAtoms(structure.models[m]);
    Frame frame;
    frame.Offset = static_cast<long long>(m); // the model's index in the structure
    frame.Time = static_cast<double>(m);
    this->AddFrame(frame);
  }
  if (atoms == 0)
  {
    structure = gemmi::Structure();
    throw ParseError(fileName + ": no atom sites (no _atom_site loop with coordinates); " + Expected);
  }
  return structure.models.size() > 1;
}

void vtkParticleMMCIFReader::ReadFileFrame(
  const std::string& fileName, const Frame& frame, vtkPolyData* output)
{
  const auto& structure = this->Impl->Structure;
  const std::size_t index = static_cast<std::size_t>(frame.Offset);
  if (index >= structure.models.size())
  {
    throw ParseError(fileName + ": model " + std::to_string(index + 1) + " is not in the file (" +
      std::to_string(structure.models.size()) + " models); " + Expected);
  }
  const gemmi::Model& model = structure.models[index];
  const vtkIdType n = static_cast<vtkIdType>(CountAtoms(model));

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  particleao::AtomArrays atoms;
  atoms.SetNumberOfValues(n);
  vtkNew<vtkStringArray> chainName;
  vtkNew<vtkUnsignedCharArray> insertion, altloc;
  chainName->SetName("chain_name");
  insertion->SetName("insertion_code");
  altloc->SetName("altloc");
  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{ chainName, insertion, altloc })
  {
    array->SetNumberOfValues(n);
  }

  vtkIdType i = 0;
  for (const auto& ch : model.chains)
  {
    const unsigned char chainId = ch.name.empty() ? ' ' : static_cast<unsigned char>(ch.name[0]);
    for (const auto& res : ch.residues)
    {
      for (const auto& atom : res.atoms)
      {
        const double x[3] = { atom.pos.x, atom.pos.y, atom.pos.z };
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        {
          throw ParseError(fileName + ": atom " + std::to_string(atom.serial) + " (" + atom.name +
            " of " + res.name + " " + res.seqid.str() + ", chain " + ch.name + ", model " +
            model.name + ") has a coordinate that is not a number; expected numbers in " +
            "_atom_site.Cartn_x, Cartn_y, Cartn_z (Å)");
        }
        int z = particleao::ElementFromSymbol(atom.element.name());
        if (z == 0)
        {
          z = particleao::ElementFromAtomName(atom.name, res.name);
        }
        points->SetPoint(i, x);
        atoms.Radius->SetValue(i, particleao::VdWRadius(z));
        atoms.Element->SetValue(i, z);
        atoms.Id->SetValue(i, atom.serial);
        atoms.Residue->SetValue(i, res.seqid.num.has_value() ? res.seqid.num.value : -1);
        atoms.Chain->SetValue(i, chainId);
        atoms.HetAtm->SetValue(i, res.het_flag == 'H' ? 1 : 0);
        atoms.AtomName->SetValue(i, atom.name);
        atoms.ResidueName->SetValue(i, res.name);
        atoms.Occupancy->SetValue(i, atom.occ);
        atoms.BFactor->SetValue(i, atom.b_iso);
        chainName->SetValue(i, ch.name);
        insertion->SetValue(i, static_cast<unsigned char>(res.seqid.icode ? res.seqid.icode : ' '));
        altloc->SetValue(i, static_cast<unsigned char>(atom.altloc_or(' ')));
        ++i;
      }
    }
  }

  output->SetPoints(points);
  auto* pd = output->GetPointData();
  atoms.AddTo(pd, true);
  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{ chainName, insertion, altloc })
  {
    pd->AddArray(array);
  }
  const gemmi::UnitCell& cell = structure.cell;
  if (cell.is_crystal())
  {
    vtkNew<vtkDoubleArray> values;
    values->SetName("cell");
    for (double v : { cell.a, cell.b, cell.c, cell.alpha, cell.beta, cell.gamma })
    {
      values->InsertNextValue(v);
    }
    output->GetFieldData()->AddArray(values);
  }
}

void vtkParticleMMCIFReader::ReadFrame(particleao::LineReader& reader, const Frame&, vtkPolyData*)
{
  reader.Fail("internal error: vtkParticleMMCIFReader reads through gemmi, not line by line");
}

void vtkParticleMMCIFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Models: " << this->Impl->Structure.models.size() << "\n";
}

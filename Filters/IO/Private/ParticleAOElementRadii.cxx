#include "ParticleAOElementRadii.h"

#include <cctype>
#include <string>

namespace particleao
{
namespace
{

// Symbols 1..103 (index = atomic number); only needed to recognise names.
const char* const Symbols[] = { "", "H", "He", "Li", "Be", "B", "C", "N", "O", "F", "Ne", "Na",
  "Mg", "Al", "Si", "P", "S", "Cl", "Ar", "K", "Ca", "Sc", "Ti", "V", "Cr", "Mn", "Fe", "Co", "Ni",
  "Cu", "Zn", "Ga", "Ge", "As", "Se", "Br", "Kr", "Rb", "Sr", "Y", "Zr", "Nb", "Mo", "Tc", "Ru",
  "Rh", "Pd", "Ag", "Cd", "In", "Sn", "Sb", "Te", "I", "Xe", "Cs", "Ba", "La", "Ce", "Pr", "Nd",
  "Pm", "Sm", "Eu", "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W", "Re", "Os",
  "Ir", "Pt", "Au", "Hg", "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th", "Pa", "U",
  "Np", "Pu", "Am", "Cm", "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr" };
constexpr int NumberOfSymbols = static_cast<int>(sizeof(Symbols) / sizeof(Symbols[0]));

// Bondi (1964); the table in the header.
struct BondiRadius
{
  int Number;
  double Radius;
};
const BondiRadius Bondi[] = { { 1, 1.20 }, { 2, 1.40 }, { 3, 1.82 }, { 6, 1.70 }, { 7, 1.55 },
  { 8, 1.52 }, { 9, 1.47 }, { 10, 1.54 }, { 11, 2.27 }, { 12, 1.73 }, { 14, 2.10 }, { 15, 1.80 },
  { 16, 1.80 }, { 17, 1.75 }, { 18, 1.88 }, { 19, 2.75 }, { 28, 1.63 }, { 29, 1.40 },
  { 30, 1.39 }, { 31, 1.87 }, { 33, 1.85 }, { 34, 1.90 }, { 35, 1.85 }, { 36, 2.02 },
  { 46, 1.63 }, { 47, 1.72 }, { 48, 1.58 }, { 49, 1.93 }, { 50, 2.17 }, { 52, 2.06 },
  { 53, 1.98 }, { 54, 2.16 }, { 78, 1.72 }, { 79, 1.66 }, { 80, 1.55 }, { 81, 1.96 },
  { 82, 2.02 }, { 92, 1.86 } };

std::string_view Trim(std::string_view s)
{
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
  {
    s.remove_suffix(1);
  }
  return s;
}

bool SameIgnoringCase(std::string_view a, std::string_view b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
      std::toupper(static_cast<unsigned char>(b[i])))
    {
      return false;
    }
  }
  return true;
}

// An ion: the atom is its whole residue ("NA" in "NA", "ZN" in "ZN").
int IonElement(std::string_view name, std::string_view residueName)
{
  name = Trim(name);
  residueName = Trim(residueName);
  return (!name.empty() && SameIgnoringCase(name, residueName)) ? ElementFromSymbol(name) : 0;
}

bool IsAlpha(char c)
{
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}

}

int ElementFromSymbol(std::string_view symbol)
{
  symbol = Trim(symbol);
  if (symbol.empty() || symbol.size() > 2)
  {
    return 0;
  }
  if (SameIgnoringCase(symbol, "D"))
  {
    return 1;
  }
  for (int z = 1; z < NumberOfSymbols; ++z)
  {
    if (SameIgnoringCase(symbol, Symbols[z]))
    {
      return z;
    }
  }
  return 0;
}

const char* ElementSymbol(int atomicNumber)
{
  return (atomicNumber > 0 && atomicNumber < NumberOfSymbols) ? Symbols[atomicNumber] : "";
}

double VdWRadius(int atomicNumber)
{
  for (const auto& entry : Bondi)
  {
    if (entry.Number == atomicNumber)
    {
      return entry.Radius;
    }
  }
  return DefaultVdWRadius;
}

int ElementFromPDBAtomName(std::string_view field, std::string_view residueName)
{
  if (int ion = IonElement(field, residueName))
  {
    return ion;
  }
  std::string padded(field.substr(0, 4));
  padded.resize(4, ' ');
  const char c0 = padded[0];
  const char c1 = padded[1];
  // Columns 13-14 are the symbol, right-justified: a blank or digit first means one letter.
  if (!IsAlpha(c0))
  {
    return IsAlpha(c1) ? ElementFromSymbol(std::string_view(&padded[1], 1)) : 0;
  }
  // Four-character hydrogen names (HG21, HH31) start in column 13.
  if (c0 == 'H' || c0 == 'h')
  {
    return 1;
  }
  if (IsAlpha(c1))
  {
    if (int z = ElementFromSymbol(std::string_view(padded.data(), 2)))
    {
      return z;
    }
  }
  return ElementFromSymbol(std::string_view(padded.data(), 1));
}

int ElementFromAtomName(std::string_view name, std::string_view residueName)
{
  if (int ion = IonElement(name, residueName))
  {
    return ion;
  }
  name = Trim(name);
  while (!name.empty() && !IsAlpha(name.front()))
  {
    name.remove_prefix(1);
  }
  if (name.empty())
  {
    return 0;
  }
  if (int z = ElementFromSymbol(name.substr(0, 1)))
  {
    return z;
  }
  return (name.size() >= 2 && IsAlpha(name[1])) ? ElementFromSymbol(name.substr(0, 2)) : 0;
}

}

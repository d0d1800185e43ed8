#include "ParticleAOLineReader.h"

#include <vtksys/SystemTools.hxx>

#include <cctype>
#include <charconv>
#include <cmath>

namespace particleao
{

namespace
{
// Magic numbers of the compressed formats a data file is commonly shipped in, and the command
// that unpacks each (the readers read plain text only).
struct Compression
{
  const char* Magic;
  std::size_t Length;
  const char* Name;
  const char* Command;
};
const Compression Compressions[] = { { "BZh", 3, "bzip2", "bunzip2 -k" },
  { "\x1f\x8b", 2, "gzip", "gunzip -k" }, { "\xfd" "7zXZ", 5, "xz", "unxz -k" },
  { "PK\x03\x04", 4, "zip", "unzip" } };
}

LineReader::LineReader(const std::string& fileName)
  : Name(fileName)
{
  if (fileName.empty())
  {
    throw ParseError("no file name given; expected SetFileName(path)", true);
  }
  if (!vtksys::SystemTools::FileExists(fileName))
  {
    throw ParseError(fileName + ": the file does not exist", true);
  }
  if (vtksys::SystemTools::FileIsDirectory(fileName))
  {
    throw ParseError(fileName + ": is a directory; expected a file", true);
  }
  this->Stream.open(fileName.c_str(), std::ios::in | std::ios::binary);
  if (!this->Stream)
  {
    throw ParseError(fileName + ": cannot open the file for reading", true);
  }
  char head[8] = { 0 };
  this->Stream.read(head, sizeof(head));
  const std::size_t got = static_cast<std::size_t>(this->Stream.gcount());
  for (const auto& c : Compressions)
  {
    if (got >= c.Length && std::string_view(head, c.Length) == std::string_view(c.Magic, c.Length))
    {
      throw ParseError(fileName + ":1: " + c.Name +
        "-compressed data; expected plain text (decompress it first: " + c.Command + " '" +
        fileName + "')");
    }
  }
  this->Stream.clear();
  this->Stream.seekg(0, std::ios::end);
  const std::streamoff size = this->Stream.tellg();
  this->Size = size > 0 ? static_cast<std::int64_t>(size) : 0;
  this->Stream.seekg(0);
}

LineReader::~LineReader() = default;

bool LineReader::Next()
{
  if (this->PushedBack)
  {
    this->PushedBack = false;
    return true;
  }
  if (!std::getline(this->Stream, this->Current))
  {
    this->Current.clear();
    return false;
  }
  // Offsets count the raw bytes, line ending included, so Seek() lands on a line start.
  this->CurrentOffset = this->NextOffset;
  this->NextOffset +=
    static_cast<std::int64_t>(this->Current.size()) + (this->Stream.eof() ? 0 : 1);
  if (!this->Current.empty() && this->Current.back() == '\r')
  {
    this->Current.pop_back();
  }
  ++this->Number;
  return true;
}

void LineReader::FailAtEnd(const std::string& expected) const
{
  if (this->Number == 0)
  {
    this->FailAt(1, "the file is empty; expected " + expected);
  }
  this->Fail("the file ends after this line (truncated?); expected " + expected);
}

void LineReader::Unread()
{
  this->PushedBack = true;
}

bool LineReader::RestIsBlank()
{
  const LinePosition blank = this->Where();
  while (this->Next())
  {
    if (!IsBlank(this->Current))
    {
      this->Seek(blank);
      this->Next();
      return false;
    }
  }
  return true;
}

void LineReader::Seek(const LinePosition& position)
{
  this->Stream.clear();
  this->Stream.seekg(static_cast<std::streamoff>(position.Offset));
  this->NextOffset = position.Offset;
  this->CurrentOffset = position.Offset;
  this->Number = position.Line > 0 ? position.Line - 1 : 0;
  this->PushedBack = false;
  this->Current.clear();
}

void LineReader::Fail(const std::string& message) const
{
  this->FailAt(this->Number > 0 ? this->Number : 1, message);
}

void LineReader::FailAt(std::size_t line, const std::string& message) const
{
  throw ParseError(this->Name + ":" + std::to_string(line) + ": " + message);
}

namespace
{
// A whole token (spaces around it and a leading '+' allowed) as a number, nothing left over.
template <typename T>
bool ParseWhole(std::string_view token, T& value)
{
  token = LineReader::Trim(token);
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}
}

bool LineReader::ParseDouble(std::string_view token, double& value)
{
  return ParseWhole(token, value) && std::isfinite(value);
}

bool LineReader::ParseInteger(std::string_view token, long long& value)
{
  return ParseWhole(token, value);
}

void LineReader::FailNotNumber(
  std::string_view token, const char* kind, const std::string& expected) const
{
  token = Trim(token);
  this->Fail((token.empty() ? std::string("an empty field") : "'" + Excerpt(token) + "'") +
    " is not " + kind + "; expected " + expected);
}

std::string_view LineReader::Columns(std::size_t first, std::size_t last) const
{
  std::string_view line(this->Current);
  if (first < 1 || first > line.size() || last < first)
  {
    return {};
  }
  return line.substr(first - 1, last - first + 1);
}

void LineReader::Split(std::string_view text, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  std::size_t i = 0;
  while (i < text.size())
  {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
    if (i > start)
    {
      tokens.push_back(text.substr(start, i - start));
    }
  }
}

std::string LineReader::Excerpt(std::string_view text, std::size_t length)
{
  text = Trim(text);
  return text.size() > length ? std::string(text.substr(0, length)) + "..." : std::string(text);
}

std::string_view LineReader::Trim(std::string_view text)
{
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
  {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
  {
    text.remove_suffix(1);
  }
  return text;
}

}

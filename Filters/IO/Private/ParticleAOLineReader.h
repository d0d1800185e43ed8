/**
 * @file ParticleAOLineReader.h
 * @brief Line-by-line text input for the particle readers, with errors that name file and line.
 *
 * Every parse error of the readers is a ParseError whose message is
 * "<file>:<line>: <what is wrong>; expected <what was expected>", so a user can open the file at
 * the line. The readers throw inside RequestInformation/RequestData and vtkParticleFileReader turns
 * the exception into one vtkErrorMacro and an empty output.
 *
 * The reader keeps the byte offset of each line (the file is opened in binary mode, "\r\n" and
 * "\n" both end a line) so that a frame found by a first scan can be read again later by seeking
 * to it (Tell/Seek). Numbers are parsed with std::from_chars: locale-independent, and a field
 * must be a number as a whole ("1.5x" is an error, not 1.5).
 */
#ifndef ParticleAOLineReader_h
#define ParticleAOLineReader_h

#include <vtksys/FStream.hxx> // For vtksys::ifstream (UTF-8 file names on Windows)

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace particleao
{

/// A file that cannot be read as the format; what() is the whole message.
class ParseError : public std::runtime_error
{
public:
  explicit ParseError(const std::string& message, bool cannotOpen = false)
    : std::runtime_error(message)
    , CannotOpen(cannotOpen)
  {
  }
  bool CannotOpen; ///< the file could not be opened at all (vtkErrorCode::CannotOpenFileError)
};

/// Where a line starts: byte offset and 1-based line number.
struct LinePosition
{
  std::int64_t Offset = 0;
  std::size_t Line = 1;
};

class LineReader
{
public:
  /**
   * Opens the file. Throws ParseError when it cannot be opened, or when it is compressed
   * (bzip2, gzip, xz, zip: the message says how to decompress it).
   */
  explicit LineReader(const std::string& fileName);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// Reads the next line (without its line ending). False at the end of the file.
  bool Next();
  /**
   * Next(), or a ParseError "file ends after line N; expected <expected>". `expected` is a
   * string or a callable returning one, called only on failure (loops over millions of lines
   * build no messages).
   */
  template <typename Expected>
  void Expect(const Expected& expected)
  {
    if (!this->Next())
    {
      this->FailAtEnd(Describe(expected));
    }
  }
  /// The ParseError of Expect() at the end of the file.
  [[noreturn]] void FailAtEnd(const std::string& expected) const;
  /// The next Next() returns the current line again (one line of push-back).
  void Unread();
  /**
   * For a blank current line: true when every line after it is blank too (they are consumed);
   * else false, and the current line is still the blank one.
   */
  bool RestIsBlank();

  const std::string& Line() const { return this->Current; }
  std::size_t LineNumber() const { return this->Number; }
  const std::string& FileName() const { return this->Name; }
  /// Position of the current line (to Seek back to it).
  LinePosition Where() const { return { this->CurrentOffset, this->Number }; }
  /// The next Next() reads the line at `position`.
  void Seek(const LinePosition& position);

  /// Bytes after the current line (its line ending excluded).
  std::size_t BytesLeft() const
  {
    return this->Size > this->NextOffset ? static_cast<std::size_t>(this->Size - this->NextOffset)
                                         : 0;
  }
  /**
   * `count` clipped to the number of lines of at least `lineBytes` bytes each (its line ending
   * included) that the rest of the file can hold: what a count read from the file may reserve
   * memory for, so that a bogus count ("10955161798 atoms" in a small file) fails where the
   * file ends instead of allocating hundreds of gigabytes first.
   */
  std::size_t ReserveFor(std::size_t count, std::size_t lineBytes = 1) const
  {
    const std::size_t bound = (this->BytesLeft() + 1) / (lineBytes > 0 ? lineBytes : 1);
    return count < bound ? count : bound;
  }

  /// Throws ParseError "file:<current line>: <message>".
  [[noreturn]] void Fail(const std::string& message) const;
  /// Throws ParseError "file:<line>: <message>".
  [[noreturn]] void FailAt(std::size_t line, const std::string& message) const;

  /// A token as a finite double, or Fail("'<token>' is not a number; expected <expected>").
  template <typename Expected>
  double ToDouble(std::string_view token, const Expected& expected) const
  {
    double value = 0.0;
    if (!ParseDouble(token, value))
    {
      this->FailNotNumber(token, "a finite number", Describe(expected));
    }
    return value;
  }
  /// A token as an integer, or Fail("'<token>' is not an integer; expected <expected>").
  template <typename Expected>
  long long ToInteger(std::string_view token, const Expected& expected) const
  {
    long long value = 0;
    if (!ParseInteger(token, value))
    {
      this->FailNotNumber(token, "an integer", Describe(expected));
    }
    return value;
  }

  /// ToInteger() for a value stored as int: also Fail("'<token>' is not a 32-bit integer; ...").
  template <typename Expected>
  int ToInt(std::string_view token, const Expected& expected) const
  {
    const long long value = this->ToInteger(token, expected);
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    {
      this->FailNotNumber(token, "a 32-bit integer", Describe(expected));
    }
    return static_cast<int>(value);
  }

  /// Columns first..last (1-based, inclusive) of the current line, clipped to its length.
  std::string_view Columns(std::size_t first, std::size_t last) const;

  /// Whitespace-separated tokens of `text` (views into it).
  static void Split(std::string_view text, std::vector<std::string_view>& tokens);
  static std::string_view Trim(std::string_view text);
  /// `text` trimmed, cut to `length` characters and "..." where longer (file content quoted
  /// in a message: a message stays one readable line whatever the file holds).
  static std::string Excerpt(std::string_view text, std::size_t length = 40);
  static bool IsBlank(std::string_view text) { return Trim(text).empty(); }
  static bool StartsWith(std::string_view text, std::string_view prefix)
  {
    return text.substr(0, prefix.size()) == prefix;
  }
  /// Parsers without the error: false when `token` is not a (finite) number.
  static bool ParseDouble(std::string_view token, double& value);
  static bool ParseInteger(std::string_view token, long long& value);

  /// What was expected, from a string or a callable that returns one.
  static std::string Describe(const std::string& expected) { return expected; }
  static std::string Describe(const char* expected) { return expected; }
  template <typename F>
  static auto Describe(const F& expected) -> decltype(std::string(expected()))
  {
    return expected();
  }

private:
  [[noreturn]] void FailNotNumber(
    std::string_view token, const char* kind, const std::string& expected) const;

  std::string Name;
  vtksys::ifstream Stream;
  std::string Current;
  std::size_t Number = 0;             // line number of Current (0 before the first)
  std::int64_t CurrentOffset = 0;     // byte offset of Current
  std::int64_t NextOffset = 0;        // byte offset of the line after Current
  std::int64_t Size = 0;              // bytes in the file
  bool PushedBack = false;
};

}

#endif

// Tests of src/core/yaml_reader.cpp: one document per file, each accessor on good input, and each
// error naming file, line and field. Lines are counted by hand in the comments beside the text.
#include "pedgait/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace pedgait {
namespace {

const std::string kFile = "dir/input.yaml";

// the InputError that `read` must throw
InputError error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", -1, "", "");
}

// the error names the file, the line and the field, and its message holds `part`
void expect_error(const std::function<void()>& read, int line, const std::string& field,
                  const std::string& part) {
  const InputError e = error_of(read);
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), field) << e.what();
  const std::string what = e.what();
  // no line known (0): none written
  const std::string prefix =
      kFile + (line > 0 ? ":" + std::to_string(line) : "") + ": " + field + ": ";
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  EXPECT_NE(what.find(part), std::string::npos) << what;
}

YAML::Node load(const std::string& text) {
  return load_one_document(text, kFile);
}

// ---- one document

TEST(LoadOneDocument, ReturnsTheDocument) {
  const YAML::Node root = load("# a comment\nname: trot\ngroups: [[FL, HR], [FR, HL]]\n");
  ASSERT_TRUE(root.IsMap());
  EXPECT_EQ(root["name"].Scalar(), "trot");
  EXPECT_EQ(root["groups"].size(), 2u);
  // an empty file is an empty document, not an error here (its reader decides)
  EXPECT_TRUE(load("").IsNull());
  EXPECT_TRUE(load("# only a comment\n").IsNull());
  // the same key in two different maps is no duplicate
  EXPECT_NO_THROW(load("a: {x: 1}\nb: {x: 2}\nc: [{x: 1}, {x: 2}]\n"));
}

TEST(LoadOneDocument, ASecondDocumentIsRefusedOnTheLineOfItsStart) {
  expect_error([] { load("a: 1\n---\na: 2\n"); }, 2, "yaml", "a second YAML document");
  // an empty second document counts: the line of its '---'
  expect_error(
      [] {
        load(
            "a: 1\n"  // 1
            "b: 2\n"  // 2
            "---\n");
      },  // 3
      3, "yaml", "a second YAML document");
  // '---' before the first document only starts it
  EXPECT_NO_THROW(load("---\na: 1\n"));
}

TEST(LoadOneDocument, AKeyGivenTwiceIsRefusedNamingItsPath) {
  expect_error(
      [] {
        load(
            "mass: 60\n"         // 1
            "hip_height: 0.3\n"  // 2
            "mass: 70\n");
      },  // 3
      3, "mass", "duplicate key");
  expect_error(
      [] {
        load(
            "links:\n"        // 1
            "  thigh: 0.3\n"  // 2
            "  thigh: 0.31\n");
      },  // 3
      3, "links.thigh", "duplicate key");
  // in a map inside a list inside a map
  expect_error(
      [] {
        load(
            "commands:\n"      // 1
            "  - [0, 1, 0]\n"  // 2
            "  - {t: 1, v: 0, w: 0, v: 2}\n");
      },  // 3
      3, "commands[1].v", "duplicate key");
  // quoted or not, it is the same key
  expect_error([] { load("name: a\n'name': b\n"); }, 2, "name", "duplicate key");
  // a duplicate in a list of lists of maps
  expect_error([] { load("x:\n  - - {a: 1, a: 2}\n"); }, 2, "x[0][0].a", "duplicate key");
}

TEST(LoadOneDocument, AliasesAreCheckedOnceNotOncePerUse) {
  // each level names the previous one ten times: 10^9 nodes if aliases were expanded
  std::string text = "l0: &l0 [a, b, c, d, e, f, g, h, i, j]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string prev = "*l" + std::to_string(level - 1);
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(load(text).IsMap());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(LoadOneDocument, SyntaxErrorsInTheProjectsWords) {
  // an unclosed flow list on line 2
  const InputError e = error_of([] { load("name: x\ncenter_of_mass: [0.0, 0.0\n"); });
  EXPECT_EQ(e.field(), "yaml");
  EXPECT_GE(e.line(), 2) << e.what();
  EXPECT_NE(std::string(e.what()).find("not valid YAML at column"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("is not closed"), std::string::npos) << e.what();
  // a tab where indentation is expected, on line 2
  expect_error([] { load("a:\n\tb: 1\n"); }, 2, "yaml", "not valid YAML");
  // lists nested deeper than the parser goes
  expect_error([] { load("a: " + std::string(600, '[') + std::string(600, ']') + "\n"); }, 1,
               "yaml", "nested more than 500 deep");
  // found by fuzzing: the parser handed out empty documents for ever
  expect_error([] { load(",ass\nma\x86\x86\x86\x1c\n"); }, 1, "yaml", "not valid YAML");
}

// Lines ended by a carriage return alone were read as one line: "a ':' where no value can
// stand". CRLF is read as it was.
TEST(LoadOneDocument, LinesEndedByACarriageReturnAloneAreRefused) {
  expect_error([] { load("gait: trot\rduration: 3\r"); }, 1, "yaml",
               "a line ends in a carriage return alone (an old Mac text file)");
  expect_error([] { load("a: 1\r\nb: 2\rc: 3\r\n"); }, 2, "yaml", "carriage return alone");
  EXPECT_EQ(load("a: 1\r\nb: 2\r\n")["b"].as<int>(), 2);
  // and at the very end
  expect_error([] { load("a: 1\nb: 2\r"); }, 2, "yaml", "carriage return alone");
}

// A raw control character (a NUL byte) where the parser stops was reported in the parser's words,
// "an unknown escape in a quoted string", in a file with no quote: it is named with its line,
// column and code. One after the parser's error leaves that error as it is.
TEST(LoadOneDocument, AControlCharacterWhereTheParserStopsIsNamed) {
  // "commands: [[0, 0.3, 0" is 21 bytes: the NUL is the 22nd
  expect_error([] { load(std::string("a: 1\ncommands: [[0, 0.3, 0\0]]\n", 31)); }, 2, "yaml",
               "not valid YAML at column 22: a control character (0x00)");
  // one the parser takes into a plain value is left to the value's reader (YamlReader::string
  // names the field)
  EXPECT_EQ(load("a: [1, 2\x01]\n")["a"][1].as<std::string>(), "2\x01");
  // after a UTF-8 byte-order mark (which the parser's positions do not count): the column is
  // the file's bytes
  expect_error([] { load(std::string("\xEF\xBB\xBF" "a: [1\0]\n", 11)); }, 1, "yaml",
               "at column 9: a control character (0x00)");
  // a NUL after the parser's stop: the parser's error
  expect_error([] { load(std::string("a: [1,\n,,]] 2\0\n", 15)); }, 2, "yaml",
               "at column 4: the text does not parse");
  // one the parser took, on a line before its stop: the parser's error (the list not closed)
  for (const std::string text : {std::string("a: [1, 2\x01]\nb: [3\n"),
                                 std::string("# a bell \x07\nb: {3\n")}) {
    const InputError e = error_of([&] { load(text); });
    EXPECT_EQ(std::string(e.what()).find("control character"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

// A quoted value with no closing quote: the parser took the rest of the file into it (a robot
// named "Light mass: 40" and no mass), and in a scenario reported the next key missing. It is
// refused where the quote opens; closed quotes, escaped and doubled ones included, are taken.
TEST(LoadOneDocument, AQuotedStringThatIsNotClosedIsRefusedWhereItOpens) {
  expect_error([] { load("name: \"Light\nmass: 40\n"); }, 1, "yaml",
               "a quoted string opened at column 7 does not close on its line");
  expect_error([] { load("a: 1\nname: 'Light\nmass: 40\n"); }, 2, "yaml",
               "a quoted string opened at column 7 does not close on its line");
  // in a flow list the parser finds the list unclosed itself
  expect_error([] { load("list: [\"a\", \"b]\n"); }, 2, "yaml", "not closed");
  EXPECT_EQ(load("name: \"a \\\" b\"\nmass: 40\n")["name"].as<std::string>(), "a \" b");
  EXPECT_EQ(load("name: 'it''s'\nmass: 40\n")["name"].as<std::string>(), "it's");
  // a quoted string over two lines is valid YAML, but a later quote (a comment's) would close
  // one left open: refused
  expect_error([] { load("name: \"two\n  lines\"\nmass: 40\n"); }, 1, "yaml", "does not close");
  expect_error([] { load("name: \"Light\nmass: 40 # end \"\n"); }, 1, "yaml", "does not close");
  // an anchor or a tag with the quote on the next line (named where the quote opens)
  expect_error([] { load("name: &a\n  \"Light\nmass: 40\n"); }, 2, "yaml",
               "opened at column 3 does not close");
  expect_error([] { load("name: !!str\n  'Light\nmass: 40\n"); }, 2, "yaml",
               "opened at column 3 does not close");
  // UTF-16 (the checks' positions are bytes)
  expect_error([] { load(std::string("\xFF\xFEn\0a\0", 6)); }, 1, "yaml", "UTF-16");
  EXPECT_EQ(load("name: it's\n")["name"].as<std::string>(), "it's");  // no quote: plain
  // after a byte-order mark, an anchor or a tag (the parser's mark stands elsewhere)
  expect_error([] { load("\xEF\xBB\xBFname: \"Light\nmass: 40\n"); }, 1, "yaml", "does not close");
  expect_error([] { load("name: &a \"Light\nmass: 40\n"); }, 1, "yaml", "does not close");
  expect_error([] { load("name: !!str \"Light\nmass: 40\n"); }, 1, "yaml", "does not close");
  expect_error([] { load("name: !!str 'Light\nmass: 40\n"); }, 1, "yaml", "does not close");
  EXPECT_EQ(load("\xEF\xBB\xBFname: \"a\"\nb: 'c'\n")["b"].as<std::string>(), "c");
  EXPECT_EQ(load("name: &a !!str \"x\"\nb: *a\n")["b"].as<std::string>(), "x");
  EXPECT_EQ(load("- !!str \"x\"\n- 'y'\n")[1].as<std::string>(), "y");
}

TEST(YamlSyntaxMessage, NamesWhatIsNotClosedAndTheColumn) {
  EXPECT_EQ(yaml_syntax_message("end of sequence flow not found", 11),
            "not valid YAML at column 12: a list '[ ... ]' is not closed");
  EXPECT_EQ(yaml_syntax_message("end of map flow not found", 0),
            "not valid YAML at column 1: a mapping '{ ... }' is not closed");
  EXPECT_EQ(yaml_syntax_message("something new", 4),
            "not valid YAML at column 5: the text does not parse");
}

// ---- keys

TEST(CheckKeys, AcceptsKnownKeysAndRemembersTheMapsLine) {
  const YAML::Node root = load(
      "# header\n"         // 1
      "name: x\n"          // 2
      "wheels:\n"          // 3
      "  diameter: 0.6\n"  // 4
      "  tread: 0.58\n");  // 5
  YamlReader r(kFile, "robot");
  r.check_keys(root, "", {"name", "wheels", "mass"});
  r.check_keys(root["wheels"], "wheels", {"diameter", "tread"});
  // a block map starts at its first key
  EXPECT_EQ(r.line(""), 2);
  EXPECT_EQ(r.line("wheels"), 4);
}

TEST(CheckKeys, AnUnknownKeyIsNamedWithTheKnownOnes) {
  const YAML::Node root = load(
      "name: x\n"           // 1
      "wheels:\n"           // 2
      "  diameter: 0.6\n"   // 3
      "  treads: 0.58\n");  // 4
  YamlReader r(kFile, "robot");
  expect_error(
      [&] {
        r.check_keys(root["wheels"], "wheels", {"diameter", "tread"});
      },
      4, "wheels.treads", "unknown key (expected one of: diameter, tread)");
  expect_error([&] { r.check_keys(root, "", {"name"}); }, 2, "wheels",
               "unknown key (expected one of: name)");
}

TEST(CheckKeys, KeysMustBePlainNames) {
  YamlReader r(kFile, "scenario");
  // at the top level the document is named
  expect_error([&] { r.check_keys(load("{a: 1}: 2\n"), "", {"a"}); }, 1, "scenario",
               "a key must be a plain name");
  expect_error([&] { r.check_keys(load("a: 1\n~: 2\n"), "", {"a"}); }, 2, "scenario",
               "a key must be a plain name");
  // inside, the map
  const YAML::Node nested = load("random:\n  ? [seed]\n  : 1\n");
  expect_error([&] { r.check_keys(nested["random"], "random", {"seed"}); }, 2, "random",
               "a key must be a plain name");
}

TEST(CheckKeys, NotAMap) {
  YamlReader r(kFile, "robot");
  expect_error([&] { r.check_keys(load("- 1\n- 2\n"), "", {"a"}); }, 1, "robot", "expected a map");
  // an empty document has no line of its own: the first
  expect_error([&] { r.check_keys(load(""), "", {"a"}); }, 1, "robot", "expected a map");
  expect_error([&] { r.check_keys(load("# nothing\n"), "", {"a"}); }, 1, "robot", "expected a map");
  const YAML::Node root = load("a: 1\nlinks: [0.3]\n");
  expect_error([&] { r.check_keys(root["links"], "links", {"thigh"}); }, 2, "links",
               "expected a map");
}

// ---- numbers

TEST(Number, ReadsDecimalNumbersAndRemembersTheirLine) {
  const YAML::Node root = load(
      "a: 0.75\n"    // 1
      "b: -1e-3\n"   // 2
      "c: +2\n"      // 3
      "d: '12.5'\n"  // 4
      "e: 1E3\n");   // 5
  YamlReader r(kFile);
  EXPECT_EQ(r.number(root["a"], "a"), 0.75);
  EXPECT_EQ(r.number(root["b"], "b"), -1e-3);
  EXPECT_EQ(r.number(root["c"], "c"), 2);
  EXPECT_EQ(r.number(root["d"], "d"), 12.5);
  EXPECT_EQ(r.number(root["e"], "e"), 1000);
  EXPECT_EQ(r.line("a"), 1);
  EXPECT_EQ(r.line("e"), 5);
  EXPECT_EQ(r.line("f"), 0);  // never read
  EXPECT_EQ(r.lines().size(), 5u);
}

TEST(Number, WrongValuesNameTheirLineAndField) {
  const YAML::Node root = load(
      "# header\n"  // 1
      "a: heavy\n"  // 2
      "b: [1]\n"    // 3
      "c: .inf\n"   // 4
      "d: -.Inf\n"  // 5
      "e: .nan\n"   // 6
      "f: 1e999\n"  // 7
      "g:\n"        // 8
      "h: ''\n"     // 9
      "i: 0x10\n"   // 10
      "j: nan\n");  // 11
  YamlReader r(kFile);
  // the key's line names an empty value (yaml-cpp marks it on the next line)
  r.check_keys(root, "", {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"});
  expect_error([&] { r.number(root["a"], "a"); }, 2, "a", "not a number 'heavy'");
  expect_error([&] { r.number(root["b"], "b"); }, 3, "b", "expected a number");
  expect_error([&] { r.number(root["c"], "c"); }, 4, "c", "not finite '.inf'");
  expect_error([&] { r.number(root["d"], "d"); }, 5, "d", "not finite '-.Inf'");
  expect_error([&] { r.number(root["e"], "e"); }, 6, "e", "not finite '.nan'");
  expect_error([&] { r.number(root["f"], "f"); }, 7, "f", "out of range '1e999'");
  // an empty value is null, not a number
  expect_error([&] { r.number(root["g"], "g"); }, 8, "g", "expected a number");
  expect_error([&] { r.number(root["h"], "h"); }, 9, "h", "missing value");
  expect_error([&] { r.number(root["i"], "i"); }, 10, "i", "not a number '0x10'");
  expect_error([&] { r.number(root["j"], "j"); }, 11, "j", "not finite 'nan'");
  // a key that is not there has no line
  expect_error([&] { r.number(root["k"], "k"); }, 0, "k", "missing");
}

TEST(Number, BoundsOnEachSide) {
  const YAML::Node root = load(
      "zero: 0\n"        // 1
      "big: 1000.5\n"    // 2
      "small: 1e-7\n");  // 3
  YamlReader r(kFile);
  EXPECT_EQ(r.number(root["zero"], "zero", {.at_least = 0}), 0);
  EXPECT_EQ(r.number(root["big"], "big", {.greater_than = 0, .at_most = 1000.5}), 1000.5);
  expect_error([&] { r.number(root["zero"], "zero", {.greater_than = 0}); }, 1, "zero",
               "must be > 0");
  expect_error([&] { r.number(root["zero"], "zero", {.at_least = 0.5}); }, 1, "zero",
               "must be >= 0.5");
  expect_error([&] { r.number(root["big"], "big", {.at_most = 1000}); }, 2, "big",
               "must be <= 1000");
  expect_error([&] { r.number(root["big"], "big", {.less_than = 1000.5}); }, 2, "big",
               "must be < 1000.5");
  expect_error([&] { r.number(root["small"], "small", {.at_least = 1e-4}); }, 3, "small",
               "must be >= 1e-04");
}

TEST(Integer, ReadsWholeNumbers) {
  const YAML::Node root = load(
      "a: 42\n"                    // 1
      "b: -7\n"                    // 2
      "c: 18446744073709551615\n"  // 3
      "d: 1.5\n"                   // 4
      "e: -1\n"                    // 5
      "f: 99999999999999999999\n"  // 6
      "g: {x: 1}\n"                // 7
      "h: 1e3\n");                 // 8
  YamlReader r(kFile);
  EXPECT_EQ(r.integer(root["a"], "a"), 42);
  EXPECT_EQ(r.integer(root["b"], "b"), -7);
  EXPECT_EQ(r.unsigned_integer(root["a"], "a"), 42u);
  EXPECT_EQ(r.unsigned_integer(root["c"], "c"), 18446744073709551615u);
  expect_error([&] { r.integer(root["d"], "d"); }, 4, "d", "not an integer '1.5'");
  expect_error([&] { r.integer(root["c"], "c"); }, 3, "c", "out of range");
  expect_error([&] { r.integer(root["g"], "g"); }, 7, "g", "expected an integer");
  expect_error([&] { r.integer(root["h"], "h"); }, 8, "h", "not an integer '1e3'");
  expect_error([&] { r.unsigned_integer(root["e"], "e"); }, 5, "e",
               "not a non-negative integer '-1'");
  expect_error([&] { r.unsigned_integer(root["d"], "d"); }, 4, "d",
               "not a non-negative integer '1.5'");
  expect_error([&] { r.unsigned_integer(root["f"], "f"); }, 6, "f", "out of range");
  expect_error([&] { r.unsigned_integer(root["g"], "g"); }, 7, "g",
               "expected a non-negative integer");
}

// ---- bool and string

TEST(Boolean, TrueOrFalseOnly) {
  const YAML::Node root = load(
      "a: true\n"      // 1
      "b: False\n"     // 2
      "c: yes\n"       // 3
      "d: 1\n"         // 4
      "e: [true]\n");  // 5
  YamlReader r(kFile);
  EXPECT_TRUE(r.boolean(root["a"], "a"));
  EXPECT_FALSE(r.boolean(root["b"], "b"));
  expect_error([&] { r.boolean(root["c"], "c"); }, 3, "c", "expected true or false, not 'yes'");
  expect_error([&] { r.boolean(root["d"], "d"); }, 4, "d", "expected true or false, not '1'");
  expect_error([&] { r.boolean(root["e"], "e"); }, 5, "e", "expected true or false");
}

TEST(String, NonEmptyUtf8WithoutControlCharacters) {
  const YAML::Node root = load(
      "name: Chariot III\n"  // 1
      "limiter: \"pedm\"\n"  // 2
      "a: ''\n"              // 3
      "b: \"x\\ty\"\n"       // 4
      "c: ab\xff\n"          // 5
      "d: [x]\n"             // 6
      "e: 12\n");            // 7
  YamlReader r(kFile);
  EXPECT_EQ(r.string(root["name"], "name"), "Chariot III");
  EXPECT_EQ(r.string(root["limiter"], "limiter"), "pedm");
  EXPECT_EQ(r.string(root["e"], "e"), "12");  // a number's text is a string too
  EXPECT_EQ(r.line("limiter"), 2);
  expect_error([&] { r.string(root["a"], "a"); }, 3, "a", "empty string");
  expect_error([&] { r.string(root["b"], "b"); }, 4, "b", "control character");
  expect_error([&] { r.string(root["c"], "c"); }, 5, "c", "not valid UTF-8");
  expect_error([&] { r.string(root["d"], "d"); }, 6, "d", "expected a string");
}

// ---- lists

TEST(Numbers, AListOfGivenLength) {
  const YAML::Node root = load(
      "center: [0.75, 0.20]\n"  // 1
      "block:\n"                // 2
      "  - 1\n"                 // 3
      "  - -2.5\n"              // 4
      "three: [1, 2, 3]\n"      // 5
      "bad:\n"                  // 6
      "  - 1\n"                 // 7
      "  - abc\n"               // 8
      "scalar: 4\n");           // 9
  YamlReader r(kFile);
  EXPECT_EQ(r.numbers(root["center"], "center", 2), (std::vector<double>{0.75, 0.20}));
  EXPECT_EQ(r.numbers(root["block"], "block", 2), (std::vector<double>{1, -2.5}));
  // the list and each entry are remembered; a block list starts at its first entry
  EXPECT_EQ(r.line("center"), 1);
  EXPECT_EQ(r.line("block"), 3);
  EXPECT_EQ(r.line("block[1]"), 4);
  expect_error([&] { r.numbers(root["three"], "three", 2); }, 5, "three",
               "expected a list of 2 numbers, found 3");
  expect_error([&] { r.numbers(root["bad"], "bad", 2); }, 8, "bad[1]", "not a number 'abc'");
  expect_error([&] { r.numbers(root["scalar"], "scalar", 2); }, 9, "scalar",
               "expected a list of 2 numbers");
}

TEST(Strings, AListOfNames) {
  const YAML::Node root = load(
      "legs: [L1, R2]\n"   // 1
      "none: []\n"         // 2
      "bad: [L1, [R2]]\n"  // 3
      "one: L1\n");        // 4
  YamlReader r(kFile);
  EXPECT_EQ(r.strings(root["legs"], "legs"), (std::vector<std::string>{"L1", "R2"}));
  EXPECT_TRUE(r.strings(root["none"], "none").empty());
  expect_error([&] { r.strings(root["bad"], "bad"); }, 3, "bad[1]", "expected a string");
  expect_error([&] { r.strings(root["one"], "one"); }, 4, "one", "expected a list of strings");
}

TEST(StringLists, TheGroupsOfAGait) {
  const YAML::Node root = load(
      "# a gait file\n"                 // 1
      "name: trot\n"                    // 2
      "limiter: pedm\n"                 // 3
      "groups: [[L1, R2], [R1, L2]]\n"  // 4
      "block:\n"                        // 5
      "  - [FL]\n"                      // 6
      "  - - FR\n"                      // 7
      "    - HL\n"                      // 8
      "flat: [L1, R2]\n"                // 9
      "empty_name:\n"                   // 10
      "  - [L1, '']\n"                  // 11
      "scalar: L1\n");                  // 12
  YamlReader r(kFile, "gait");
  r.check_keys(root, "", {"name", "limiter", "groups", "block", "flat", "empty_name", "scalar"});
  EXPECT_EQ(r.string(root["name"], "name"), "trot");
  EXPECT_EQ(r.string(root["limiter"], "limiter"), "pedm");
  using Groups = std::vector<std::vector<std::string>>;
  EXPECT_EQ(r.string_lists(root["groups"], "groups"), (Groups{{"L1", "R2"}, {"R1", "L2"}}));
  EXPECT_EQ(r.string_lists(root["block"], "block"), (Groups{{"FL"}, {"FR", "HL"}}));
  // every group and every name is remembered with its line, for errors found later
  EXPECT_EQ(r.line("groups"), 4);
  EXPECT_EQ(r.line("groups[1][0]"), 4);
  EXPECT_EQ(r.line("block[1]"), 7);
  EXPECT_EQ(r.line("block[1][1]"), 8);
  // a flat list is not a list of lists: its first entry is named
  expect_error([&] { r.string_lists(root["flat"], "flat"); }, 9, "flat[0]",
               "expected a list of strings");
  expect_error([&] { r.string_lists(root["empty_name"], "empty_name"); }, 11, "empty_name[0][1]",
               "empty string");
  expect_error([&] { r.string_lists(root["scalar"], "scalar"); }, 12, "scalar",
               "expected a list of lists, like [[a, b], [c]]");
}

// ---- fail and paths

TEST(Fail, NamesFileLineAndField) {
  const YAML::Node root = load("a: 1\nb:\n  c: 2\n");
  const YamlReader r(kFile);
  expect_error([&] { r.fail(root["b"]["c"], "b.c", "too large"); }, 3, "b.c", "too large");
  // a node that is not there has no line
  expect_error([&] { r.fail(root["x"], "x", "missing"); }, 0, "x", "missing");
  EXPECT_STREQ(error_of([&] { r.fail(root["a"], "a", "wrong"); }).what(),
               "dir/input.yaml:1: a: wrong");
}

TEST(Paths, JoinAndEntry) {
  EXPECT_EQ(YamlReader::join("", "name"), "name");
  EXPECT_EQ(YamlReader::join("legs.FL", "base"), "legs.FL.base");
  EXPECT_EQ(YamlReader::entry("groups", 1), "groups[1]");
  EXPECT_EQ(YamlReader::entry(YamlReader::entry("groups", 1), 0), "groups[1][0]");
}

}  // namespace
}  // namespace pedgait

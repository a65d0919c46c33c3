#include "Dictionary.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using seep::Dictionary;
using seep::InputError;

namespace {

// The InputError thrown by `action`; fails the test if none is thrown.
InputError errorOf(const std::function<void()>& action)
{
    try
    {
        action();
    }
    catch (const InputError& error)
    {
        return error;
    }
    ADD_FAILURE() << "expected an InputError";
    return InputError("", 0, "no error");
}

InputError parseError(const std::string& text, const std::string& fileName = "system/controlDict")
{
    return errorOf([&] { Dictionary::parse(text, fileName); });
}

std::string what(const InputError& error) { return error.what(); }

// A fresh folder per test under the system temporary directory, removed afterwards.
class TempDir
{
public:
    TempDir()
    {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = fs::temp_directory_path() / ("seepDictionaryTests-" + std::to_string(std::random_device()()));
        path_ = root_ / test->name();
        fs::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ignored;
        fs::remove_all(root_, ignored);
    }
    fs::path write(const std::string& relative, const std::string& text) const
    {
        const fs::path file = path_ / relative;
        fs::create_directories(file.parent_path());
        std::ofstream(file) << text;
        return file;
    }
    const fs::path& path() const { return path_; }
    // `action()` run with this folder as the working directory
    Dictionary inside(const std::function<Dictionary()>& action) const
    {
        const fs::path previous = fs::current_path();
        fs::current_path(path_);
        try
        {
            Dictionary result = action();
            fs::current_path(previous);
            return result;
        }
        catch (...)
        {
            fs::current_path(previous);
            throw;
        }
    }

private:
    fs::path root_;
    fs::path path_;
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Syntax

TEST(Dictionary, ReadsKeywordValueEntries)
{
    const Dictionary d =
        Dictionary::parse("endTime 10;\ndeltaT 1e-3;\nsolver laminar;\ntitle \"dam break\";\n", "system/controlDict");
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 10.0);
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 1e-3);
    EXPECT_EQ(d.get<std::string>("solver"), "laminar");
    EXPECT_EQ(d.get<std::string>("title"), "dam break");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"endTime", "deltaT", "solver", "title"}));
    EXPECT_EQ(d.name(), "system/controlDict");
    EXPECT_EQ(d.entry("deltaT").where.line, 2);
    EXPECT_EQ(d.entry("deltaT").where.file, "system/controlDict");
}

TEST(Dictionary, ClassifiesNumbersAndWords)
{
    const Dictionary d =
        Dictionary::parse("a 1; b -2.5; c 1e-3; d 1.5E+2; e .5; f 5.; g +3;"
                          "w1 laminar; w2 Ergun; w3 0.5e; w4 1.5x; w5 a-b; w6 ns::type<scalar>; w7 -; w8 e5; w9 1e+;",
                          "f");
    const std::vector<std::pair<std::string, double>> numbers{{"a", 1},   {"b", -2.5}, {"c", 1e-3}, {"d", 150},
                                                              {"e", 0.5}, {"f", 5},    {"g", 3}};
    for (const auto& [key, value] : numbers)
    {
        ASSERT_EQ(d.entry(key).tokens.size(), 1u) << key;
        EXPECT_EQ(d.entry(key).tokens[0].type, seep::Token::Type::number) << key;
        EXPECT_DOUBLE_EQ(d.get<double>(key), value) << key;
    }
    const std::vector<std::pair<std::string, std::string>> words{
        {"w1", "laminar"},          {"w2", "Ergun"}, {"w3", "0.5e"}, {"w4", "1.5x"}, {"w5", "a-b"},
        {"w6", "ns::type<scalar>"}, {"w7", "-"},     {"w8", "e5"},   {"w9", "1e+"}};
    for (const auto& [key, text] : words)
    {
        EXPECT_EQ(d.entry(key).tokens[0].type, seep::Token::Type::word) << key;
        EXPECT_EQ(d.get<std::string>(key), text) << key;
    }
}

TEST(Dictionary, ReadsQuotedStringsWithEscapes)
{
    const Dictionary d = Dictionary::parse(R"(a "say \"hi\""; b "back\\slash"; c "// not /* a comment"; d "";)", "f");
    EXPECT_EQ(d.get<std::string>("a"), "say \"hi\"");
    EXPECT_EQ(d.get<std::string>("b"), "back\\slash");
    EXPECT_EQ(d.get<std::string>("c"), "// not /* a comment");
    EXPECT_EQ(d.get<std::string>("d"), "");
    EXPECT_EQ(d.entry("a").tokens[0].type, seep::Token::Type::string);
}

TEST(Dictionary, SkipsCommentsAndCountsTheirLines)
{
    const Dictionary d = Dictionary::parse("// header comment\n"
                                           "/* a block\n"
                                           "   over lines */ a 1; // trailing\n"
                                           "b /* inline */ 2;\n"
                                           "/**/ c 3;\n",
                                           "f");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(d.entry("a").where.line, 3);
    EXPECT_EQ(d.entry("b").where.line, 4);
    EXPECT_EQ(d.entry("c").where.line, 5);
    EXPECT_EQ(d.get<int>("b"), 2);
}

TEST(Dictionary, ReadsNestedSubDictionaries)
{
    const Dictionary d = Dictionary::parse("porosity 0.4;\n"
                                           "dam\n"
                                           "{\n"
                                           "    k 1e-9;\n"
                                           "    inner { depth 2; }\n"
                                           "}\n"
                                           "after 1;\n",
                                           "constant/porousProperties");
    ASSERT_TRUE(d.isDict("dam"));
    EXPECT_FALSE(d.isDict("porosity"));
    EXPECT_FALSE(d.isDict("nothing"));
    const Dictionary& dam = d.subDict("dam");
    EXPECT_EQ(dam.name(), "constant/porousProperties/dam");
    EXPECT_EQ(dam.where().line, 3);
    EXPECT_EQ(dam.where().file, "constant/porousProperties");
    EXPECT_DOUBLE_EQ(dam.get<double>("k"), 1e-9);
    EXPECT_EQ(dam.subDict("inner").name(), "constant/porousProperties/dam/inner");
    EXPECT_EQ(dam.subDict("inner").get<int>("depth"), 2);
    EXPECT_TRUE(d.entry("dam").tokens.empty());
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"porosity", "dam", "after"}));
    EXPECT_FALSE(dam.found("porosity")); // lookups do not reach the enclosing dictionary
}

TEST(Dictionary, DropsTheFoamFileHeader)
{
    const Dictionary d = Dictionary::parse("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                                           "    object controlDict;\n}\n\nendTime 1;\n",
                                           "system/controlDict");
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_EQ(d.keys(), std::vector<std::string>{"endTime"});
    // but its syntax is checked
    EXPECT_EQ(parseError("FoamFile { version 2.0 }\n").line(), 1);
}

TEST(Dictionary, ToleratesSemicolonAfterBraceAndEmptyInput)
{
    const Dictionary d = Dictionary::parse("a { b 1; };\n;\n", "f");
    EXPECT_EQ(d.subDict("a").get<int>("b"), 1);
    EXPECT_TRUE(Dictionary::parse("", "f").entries().empty());
    EXPECT_TRUE(Dictionary::parse("// only a comment\n", "f").entries().empty());
}

TEST(Dictionary, LaterDuplicateOverridesEarlier)
{
    const Dictionary d = Dictionary::parse("a 1;\nb 2;\na 3;\nsub { x 1; }\nsub { y 2; }\n", "f");
    EXPECT_EQ(d.get<int>("a"), 3);
    EXPECT_EQ(d.entry("a").where.line, 3);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "sub"}));
    EXPECT_FALSE(d.subDict("sub").found("x"));
    EXPECT_EQ(d.subDict("sub").get<int>("y"), 2);
}

TEST(Dictionary, KeepsListTokens)
{
    const Dictionary d = Dictionary::parse("nested ((1 2) (3 (4 5)) word \"s\");\nempty ();\n", "f");
    const auto& tokens = d.entry("nested").tokens;
    std::string text;
    for (const auto& token : tokens) text += token.text + " ";
    EXPECT_EQ(text, "( ( 1 2 ) ( 3 ( 4 5 ) ) word s ) ");
    EXPECT_EQ(tokens.front().type, seep::Token::Type::punctuation);
    EXPECT_EQ(d.entry("empty").tokens.size(), 2u);
}

TEST(Dictionary, KeepsLineOfEachTokenInMultiLineValues)
{
    const Dictionary d = Dictionary::parse("vertices\n(\n    (0 0 0)\n    (1 0 0)\n);\n", "f");
    const auto& tokens = d.entry("vertices").tokens;
    EXPECT_EQ(tokens.front().where.line, 2);
    EXPECT_EQ(tokens[1].where.line, 3);
    EXPECT_EQ(tokens.back().where.line, 5);
}

TEST(Dictionary, AcceptsQuotedKeywords)
{
    const Dictionary d = Dictionary::parse("\"(U|k)\" { solver PBiCG; }\n", "f");
    EXPECT_EQ(d.subDict("(U|k)").get<std::string>("solver"), "PBiCG");
}

// ---------------------------------------------------------------------------------------------
// Typed reads

TEST(Dictionary, ReadsIntegers)
{
    const Dictionary d = Dictionary::parse("n 42; m -7; big 3000000000; plus +5;", "f");
    EXPECT_EQ(d.get<int>("n"), 42);
    EXPECT_EQ(d.get<int>("m"), -7);
    EXPECT_EQ(d.get<int>("plus"), 5);
    EXPECT_EQ(d.get<long>("big"), 3000000000L);
    const InputError error = errorOf([&] { d.get<int>("big"); });
    EXPECT_NE(what(error).find("out of range for an integer"), std::string::npos) << what(error);
}

TEST(Dictionary, IntegerRejectsFractionsAndExponents)
{
    const Dictionary d = Dictionary::parse("a 1;\nn 1.5;\ne 1e3;\nw abc;\n", "system/controlDict");
    EXPECT_EQ(what(errorOf([&] { d.get<int>("n"); })),
              "system/controlDict:2: keyword 'n': expected an integer, found '1.5'");
    EXPECT_EQ(errorOf([&] { d.get<long>("n"); }).line(), 2);
    EXPECT_EQ(errorOf([&] { d.get<int>("e"); }).line(), 3);
    EXPECT_EQ(errorOf([&] { d.get<long>("w"); }).line(), 4);
}

TEST(Dictionary, DoubleRejectsWordsAndExtraTokens)
{
    const Dictionary d = Dictionary::parse("a 1;\nb 2;\nc 3;\n\n\n\n\n\n\n\n\nendTime abc;\nx 1.5x;\ny 1 2;\nz;\n"
                                           "v (1 2);\nsub { }\nq \"1\";\nhuge 1e999;\n",
                                           "system/controlDict");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("endTime"); })),
              "system/controlDict:12: keyword 'endTime': expected a number, found 'abc'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("x"); })),
              "system/controlDict:13: keyword 'x': expected a number, found '1.5x'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("y"); })),
              "system/controlDict:14: keyword 'y': expected a number, found '1 2'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("z"); })),
              "system/controlDict:15: keyword 'z': expected a number, found nothing");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("v"); })),
              "system/controlDict:16: keyword 'v': expected a number, found '(1 2)'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("sub"); })),
              "system/controlDict:17: keyword 'sub': expected a number, found a dictionary");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("q"); })),
              "system/controlDict:18: keyword 'q': expected a number, found '\"1\"'");
    EXPECT_EQ(errorOf([&] { d.get<double>("huge"); }).line(), 19);
}

TEST(Dictionary, ReadsSwitches)
{
    const Dictionary d = Dictionary::parse("a true; b false; c on; d off; e yes; f no;\ng True;\nh 1;\n", "f");
    EXPECT_TRUE(d.get<bool>("a"));
    EXPECT_FALSE(d.get<bool>("b"));
    EXPECT_TRUE(d.get<bool>("c"));
    EXPECT_FALSE(d.get<bool>("d"));
    EXPECT_TRUE(d.get<bool>("e"));
    EXPECT_FALSE(d.get<bool>("f"));
    const InputError error = errorOf([&] { d.get<bool>("g"); }); // case-sensitive, as OpenFOAM
    EXPECT_EQ(error.line(), 2);
    EXPECT_NE(what(error).find("true/false, on/off, yes/no"), std::string::npos) << what(error);
    EXPECT_EQ(errorOf([&] { d.get<bool>("h"); }).line(), 3);
}

TEST(Dictionary, StringTakesWordOrQuotedString)
{
    const Dictionary d = Dictionary::parse("a word;\nb \"two words\";\nc 2.0;\nd (x);\ne a b;\n", "f");
    EXPECT_EQ(d.get<std::string>("a"), "word");
    EXPECT_EQ(d.get<std::string>("b"), "two words");
    EXPECT_EQ(what(errorOf([&] { d.get<std::string>("c"); })),
              "f:3: keyword 'c': expected a word or a quoted string, found '2.0'");
    EXPECT_EQ(errorOf([&] { d.get<std::string>("d"); }).line(), 4);
    EXPECT_EQ(errorOf([&] { d.get<std::string>("e"); }).line(), 5);
}

TEST(Dictionary, GetOrDefault)
{
    const Dictionary d = Dictionary::parse("a 2;\nbad x;\n", "f");
    EXPECT_EQ(d.getOrDefault<int>("a", 5), 2);
    EXPECT_EQ(d.getOrDefault<int>("missing", 5), 5);
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("missing", 0.5), 0.5);
    EXPECT_EQ(d.getOrDefault<long>("missing", 7L), 7L);
    EXPECT_TRUE(d.getOrDefault<bool>("missing", true));
    EXPECT_EQ(d.getOrDefault<std::string>("missing", "x"), "x");
    EXPECT_EQ(errorOf([&] { d.getOrDefault<double>("bad", 1.0); }).line(), 2); // present but wrong
}

TEST(Dictionary, ReadsVectorsOfExactlyNNumbers)
{
    const Dictionary d = Dictionary::parse("g (0 -9.81 0);\np (1 2);\nshort (0 -9.81);\nw (0 a 0);\nn 3;\n"
                                           "open (1 2 3) x;\n",
                                           "constant/g");
    EXPECT_EQ(d.getNumbers("g", 3), (std::vector<double>{0, -9.81, 0}));
    EXPECT_EQ(d.getNumbers("p", 2), (std::vector<double>{1, 2}));
    EXPECT_EQ(what(errorOf([&] { d.getNumbers("short", 3); })),
              "constant/g:3: keyword 'short': expected a vector of 3 numbers (x y z), found '(0 -9.81)'");
    EXPECT_EQ(errorOf([&] { d.getNumbers("g", 2); }).line(), 1);
    EXPECT_EQ(errorOf([&] { d.getNumbers("w", 3); }).line(), 4);
    EXPECT_EQ(errorOf([&] { d.getNumbers("n", 3); }).line(), 5);
    EXPECT_EQ(errorOf([&] { d.getNumbers("open", 3); }).line(), 6);
}

TEST(Dictionary, ReadsScalarLists)
{
    const Dictionary d =
        Dictionary::parse("a (1 2.5 -3);\nempty ();\nsized 2(4 5);\nwrong 3(4 5);\nbad (1 (2));\n", "f");
    EXPECT_EQ(d.getScalarList("a"), (std::vector<double>{1, 2.5, -3}));
    EXPECT_TRUE(d.getScalarList("empty").empty());
    EXPECT_EQ(d.getScalarList("sized"), (std::vector<double>{4, 5}));
    const InputError error = errorOf([&] { d.getScalarList("wrong"); });
    EXPECT_EQ(error.line(), 4);
    EXPECT_NE(what(error).find("size 3 does not match its 2 elements"), std::string::npos) << what(error);
    EXPECT_EQ(errorOf([&] { d.getScalarList("bad"); }).line(), 5);
}

TEST(Dictionary, ReadsVectorLists)
{
    const Dictionary d = Dictionary::parse("points\n(\n    (0 0 0)\n    (1 2 3)\n);\n"
                                           "flat ((0 1) (2 3));\n"
                                           "sized 1((1 2 3));\n"
                                           "broken\n(\n    (0 0 0)\n    (1 2)\n);\n"
                                           "scalar (1 2 3);\n",
                                           "f");
    EXPECT_EQ(d.getVectorList("points", 3), (std::vector<std::vector<double>>{{0, 0, 0}, {1, 2, 3}}));
    EXPECT_EQ(d.getVectorList("flat", 2), (std::vector<std::vector<double>>{{0, 1}, {2, 3}}));
    EXPECT_EQ(d.getVectorList("sized", 3).size(), 1u);
    EXPECT_EQ(what(errorOf([&] { d.getVectorList("broken", 3); })),
              "f:11: keyword 'broken': element 1: expected 3 numbers (x y z), found '(1 2)'");
    EXPECT_EQ(errorOf([&] { d.getVectorList("scalar", 3); }).line(), 13);
}

TEST(Dictionary, GetWordChecksAllowedValues)
{
    const Dictionary d = Dictionary::parse("a 1;\ndrag Ergn;\nother xyzzy;\n", "constant/porousProperties");
    const std::set<std::string> models{"Ergun", "laminar", "Forchheimer"};
    EXPECT_EQ(what(errorOf([&] { d.getWord("drag", models); })),
              "constant/porousProperties:2: keyword 'drag': unknown value 'Ergn'; did you mean 'Ergun'? "
              "(valid: Ergun, Forchheimer, laminar)");
    EXPECT_EQ(what(errorOf([&] { d.getWord("other", models); })),
              "constant/porousProperties:3: keyword 'other': unknown value 'xyzzy' "
              "(valid: Ergun, Forchheimer, laminar)");
    const Dictionary wrongType = Dictionary::parse("drag 2;\nlist (Ergun);\n", "f");
    EXPECT_EQ(what(errorOf([&] { wrongType.getWord("drag", models); })),
              "f:1: keyword 'drag': unknown value '2' (valid: Ergun, Forchheimer, laminar)");
    EXPECT_EQ(what(errorOf([&] { wrongType.getWord("list", models); })),
              "f:2: keyword 'list': expected a word (valid: Ergun, Forchheimer, laminar), found '(Ergun)'");
    const Dictionary ok = Dictionary::parse("drag Ergun;\nquoted \"laminar\";\n", "f");
    EXPECT_EQ(ok.getWord("quoted", models), "laminar");
    EXPECT_EQ(ok.getWord("drag", models), "Ergun");
    EXPECT_EQ(ok.getWordOrDefault("drag", models, "laminar"), "Ergun");
    EXPECT_EQ(ok.getWordOrDefault("missing", models, "laminar"), "laminar");
    EXPECT_EQ(errorOf([&] { d.getWordOrDefault("drag", models, "laminar"); }).line(), 2);
}

// ---------------------------------------------------------------------------------------------
// Lists of dictionaries

TEST(Dictionary, ReadsListsOfNamedAndUnnamedDictionaries)
{
    const Dictionary d = Dictionary::parse("blocks\n"
                                           "(\n"
                                           "    fluid\n"
                                           "    {\n"
                                           "        min (0 0 0);\n"
                                           "        inner { a 1; }\n"
                                           "    }\n"
                                           "    soil { min (1 1 1); }\n"
                                           "    { anonymous yes; }\n"
                                           ");\n"
                                           "none ();\n",
                                           "constant/blockDict");
    const auto blocks = d.getDictList("blocks");
    ASSERT_EQ(blocks.size(), 3u);
    EXPECT_EQ(blocks[0].first, "fluid");
    EXPECT_EQ(blocks[0].second.name(), "constant/blockDict/blocks/fluid");
    EXPECT_EQ(blocks[0].second.where().line, 4);
    EXPECT_EQ(blocks[0].second.entry("min").where.line, 5);
    EXPECT_EQ(blocks[0].second.getNumbers("min", 3), (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(blocks[0].second.subDict("inner").get<int>("a"), 1);
    EXPECT_EQ(blocks[0].second.subDict("inner").name(), "constant/blockDict/blocks/fluid/inner");
    EXPECT_EQ(blocks[1].first, "soil");
    EXPECT_EQ(blocks[1].second.where().line, 8);
    EXPECT_EQ(blocks[2].first, "");
    EXPECT_TRUE(blocks[2].second.get<bool>("anonymous"));
    EXPECT_EQ(blocks[2].second.name(), "constant/blockDict/blocks/2");
    EXPECT_TRUE(d.getDictList("none").empty());

    const InputError missing = errorOf([&] { blocks[1].second.get<double>("k"); });
    EXPECT_EQ(what(missing),
              "constant/blockDict:8: missing keyword 'k' in dictionary 'constant/blockDict/blocks/soil'");
}

TEST(Dictionary, DictListRejectsOtherValues)
{
    const Dictionary d =
        Dictionary::parse("a 1;\nnums (1 2);\nword fluid;\nsub { }\nmixed\n(\n  f { }\n  3\n);\n", "f");
    EXPECT_EQ(errorOf([&] { d.getDictList("nums"); }).line(), 2);
    EXPECT_EQ(errorOf([&] { d.getDictList("word"); }).line(), 3);
    EXPECT_EQ(errorOf([&] { d.getDictList("sub"); }).line(), 4);
    const InputError mixed = errorOf([&] { d.getDictList("mixed"); });
    EXPECT_EQ(mixed.line(), 8);
    EXPECT_NE(what(mixed).find("keyword 'mixed'"), std::string::npos) << what(mixed);
    EXPECT_NE(what(mixed).find("'3'"), std::string::npos) << what(mixed);
}

TEST(Dictionary, ListDictionariesExpandMacrosInTheirOwnScope)
{
    const Dictionary d = Dictionary::parse("size 2;\n"
                                           "base { rho 1000; }\n"
                                           "blocks\n"
                                           "(\n"
                                           "    fluid { $base; n $size; twice $n; }\n"
                                           "    soil { rho 2000; }\n"
                                           "    $base\n" // a dictionary macro becomes an unnamed element
                                           ");\n",
                                           "f");
    const auto blocks = d.getDictList("blocks");
    ASSERT_EQ(blocks.size(), 3u);
    EXPECT_EQ(blocks[0].second.get<int>("rho"), 1000);
    EXPECT_EQ(blocks[0].second.get<int>("twice"), 2);
    EXPECT_EQ(blocks[1].second.get<int>("rho"), 2000);
    EXPECT_EQ(blocks[2].first, "");
    EXPECT_EQ(blocks[2].second.get<int>("rho"), 1000);
}

// ---------------------------------------------------------------------------------------------
// Macros

TEST(Dictionary, ExpandsMacrosFromThisAndEnclosingDictionaries)
{
    const Dictionary d = Dictionary::parse("rho 1000;\n"
                                           "g (0 -9.81 0);\n"
                                           "copy $rho;\n"
                                           "list ($rho 2 $rho);\n"
                                           "outer\n"
                                           "{\n"
                                           "    h 2;\n"
                                           "    inner { p $rho; hh $h; gg $g; }\n"
                                           "}\n",
                                           "f");
    EXPECT_EQ(d.get<int>("copy"), 1000);
    EXPECT_EQ(d.getScalarList("list"), (std::vector<double>{1000, 2, 1000}));
    const Dictionary& inner = d.subDict("outer").subDict("inner");
    EXPECT_EQ(inner.get<int>("p"), 1000);
    EXPECT_EQ(inner.get<int>("hh"), 2);
    EXPECT_EQ(inner.getNumbers("gg", 3), (std::vector<double>{0, -9.81, 0}));
}

TEST(Dictionary, InnermostDefinitionWinsAndUsesValueSeenSoFar)
{
    const Dictionary d = Dictionary::parse("x 1;\n"
                                           "a { x 2; y $x; }\n"
                                           "b { y $x; x 3; z $x; }\n"
                                           "c $x;\n"
                                           "x 4;\n"
                                           "d $x;\n",
                                           "f");
    EXPECT_EQ(d.subDict("a").get<int>("y"), 2);
    EXPECT_EQ(d.subDict("b").get<int>("y"), 1);
    EXPECT_EQ(d.subDict("b").get<int>("z"), 3);
    EXPECT_EQ(d.get<int>("c"), 1);
    EXPECT_EQ(d.get<int>("d"), 4);
}

TEST(Dictionary, ExpandsScopedAndTopLevelMacros)
{
    const Dictionary d = Dictionary::parse("x 0;\n"
                                           "geometry { box { min (0 0 0); max (1 2 3); } x 7; }\n"
                                           "a $geometry.box.max;\n"
                                           "b $geometry.x;\n"
                                           "s\n"
                                           "{\n"
                                           "    x 5;\n"
                                           "    geometry { x 9; }\n"
                                           "    local $x;\n"
                                           "    top $:x;\n"
                                           "    scoped $geometry.x;\n"
                                           "    topScoped $:geometry.x;\n"
                                           "}\n"
                                           "dotted.key 11;\n"
                                           "c $dotted.key;\n",
                                           "f");
    EXPECT_EQ(d.getNumbers("a", 3), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<int>("b"), 7);
    const Dictionary& s = d.subDict("s");
    EXPECT_EQ(s.get<int>("local"), 5);
    EXPECT_EQ(s.get<int>("top"), 0);
    EXPECT_EQ(s.get<int>("scoped"), 9);
    EXPECT_EQ(s.get<int>("topScoped"), 7);
    EXPECT_EQ(d.get<int>("c"), 11);
}

TEST(Dictionary, NestedMacrosAreExpandedOnce)
{
    const Dictionary d = Dictionary::parse("a 1;\nb ($a $a);\nc ($b $b);\nd { v $c; }\ne $d.v;\n", "f");
    EXPECT_EQ(d.getVectorList("c", 2), (std::vector<std::vector<double>>{{1, 1}, {1, 1}}));
    EXPECT_EQ(d.getVectorList("e", 2).size(), 2u);
    for (const auto& token : d.entry("e").tokens) EXPECT_NE(token.text[0], '$');
}

TEST(Dictionary, MergesDictionaryMacroStandingAsEntry)
{
    const Dictionary d = Dictionary::parse("base { rho 1000; mu 1e-3; sub { a 1; } }\n"
                                           "water\n"
                                           "{\n"
                                           "    $base;\n"
                                           "    mu 2e-3;\n"
                                           "}\n"
                                           "oil { $base mu 5; }\n" // without ';' as OpenFOAM allows
                                           "air { mu 1; $base; }\n",
                                           "constant/fluids");
    const Dictionary& water = d.subDict("water");
    EXPECT_EQ(water.get<int>("rho"), 1000);
    EXPECT_DOUBLE_EQ(water.get<double>("mu"), 2e-3);
    EXPECT_EQ(water.subDict("sub").name(), "constant/fluids/water/sub");
    EXPECT_EQ(water.keys(), (std::vector<std::string>{"rho", "mu", "sub"}));
    EXPECT_EQ(d.subDict("oil").get<int>("mu"), 5);
    EXPECT_DOUBLE_EQ(d.subDict("air").get<double>("mu"), 1e-3); // the merge came later
    EXPECT_EQ(d.subDict("base").subDict("sub").name(), "constant/fluids/base/sub");
}

TEST(Dictionary, MacroNamingDictionaryAsValueCopiesIt)
{
    const Dictionary d = Dictionary::parse("inlet { type fixedValue; value (1 0 0); }\noutlet $inlet;\n", "0/U");
    ASSERT_TRUE(d.isDict("outlet"));
    EXPECT_EQ(d.subDict("outlet").get<std::string>("type"), "fixedValue");
    EXPECT_EQ(d.subDict("outlet").name(), "0/U/outlet");
}

TEST(Dictionary, UndefinedMacroNamesFileLineAndMacro)
{
    InputError error = parseError("a 1;\nb\n(\n  1 $missing\n);\n");
    EXPECT_EQ(what(error), "system/controlDict:4: undefined macro '$missing'");
    EXPECT_EQ(error.file(), "system/controlDict");
    EXPECT_EQ(error.line(), 4);

    EXPECT_EQ(parseError("s { a 1; }\nb $s.b;\n").line(), 2);
    EXPECT_EQ(parseError("s { a 1; }\nb $a;\n").line(), 2);              // not visible outside s
    EXPECT_EQ(parseError("s { t { a 1; } }\nb $:t.a;\n").line(), 2);     // t is not top-level
    EXPECT_EQ(parseError("s\n{\n    x $s.y;\n    y 1;\n}\n").line(), 3); // s is not finished
    error = parseError("a 1;\n$nothing;\n");
    EXPECT_EQ(what(error), "system/controlDict:2: undefined macro '$nothing'");
}

TEST(Dictionary, MacroErrors)
{
    InputError error = parseError("a 1;\n$a;\n");
    EXPECT_EQ(error.line(), 2);
    EXPECT_NE(what(error).find("'$a'"), std::string::npos) << what(error);
    EXPECT_NE(what(error).find("must name a dictionary"), std::string::npos) << what(error);
    EXPECT_EQ(parseError("a $;\n").line(), 1);
    EXPECT_EQ(parseError("a 1;\nb $:;\n").line(), 2);
}

// ---------------------------------------------------------------------------------------------
// Directives and includes

TEST(Dictionary, IncludesFilesRelativeToTheIncludingFile)
{
    const TempDir dir;
    dir.write("system/controlDict", "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
                                    "#include \"include/times\"\n"
                                    "after $endTime;\n"
                                    "sub\n"
                                    "{\n"
                                    "    #include \"include/times\"\n"
                                    "}\n");
    dir.write("system/include/times", "FoamFile { version 2.0; format ascii; class dictionary; object times; }\n"
                                      "endTime 10;\n"
                                      "#include \"../../constant/deltaT\"\n");
    dir.write("constant/deltaT", "deltaT 0.5; twice $endTime;\n");
    const Dictionary d = Dictionary::readFile(dir.path() / "system/controlDict");
    EXPECT_EQ(d.get<int>("endTime"), 10);
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 0.5);
    EXPECT_EQ(d.get<int>("twice"), 10);
    EXPECT_EQ(d.get<int>("after"), 10);
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"endTime", "deltaT", "twice", "after", "sub"}));
    EXPECT_EQ(d.subDict("sub").get<int>("endTime"), 10);
    EXPECT_FALSE(d.subDict("sub").found("FoamFile"));

    const seep::Entry& endTime = d.entry("endTime");
    EXPECT_EQ(endTime.where.line, 2);
    EXPECT_EQ(fs::path(endTime.where.file), (dir.path() / "system/include/times").lexically_normal());
    EXPECT_EQ(fs::path(d.entry("deltaT").where.file), (dir.path() / "constant/deltaT").lexically_normal());
}

TEST(Dictionary, ReadFileUsesThePathAsPassed)
{
    const TempDir dir;
    dir.write("system/controlDict", "endTime abc;\n#include \"defaults\"\n");
    dir.write("system/defaults", "deltaT x;\n");
    const Dictionary d = dir.inside([] { return Dictionary::readFile("system/controlDict"); });
    EXPECT_EQ(d.name(), "system/controlDict");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("endTime"); })),
              "system/controlDict:1: keyword 'endTime': expected a number, found 'abc'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("deltaT"); })),
              "system/defaults:1: keyword 'deltaT': expected a number, found 'x'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("missing"); })),
              "system/controlDict: missing keyword 'missing' in dictionary 'system/controlDict'");
}

TEST(Dictionary, IncludeInsideListDictionary)
{
    const TempDir dir;
    dir.write("case/blocks", "blocks ( fluid { #include \"fluidProps\" } );\n");
    dir.write("case/fluidProps", "rho 998;\n");
    const Dictionary d = Dictionary::readFile(dir.path() / "case/blocks");
    EXPECT_EQ(d.getDictList("blocks").at(0).second.get<int>("rho"), 998);
}

TEST(Dictionary, MissingIncludeNamesTheIncludingFileAndLine)
{
    const TempDir dir;
    const fs::path file = dir.write("system/controlDict", "a 1;\n\n#include \"nothere\"\n");
    const InputError error = errorOf([&] { Dictionary::readFile(file); });
    EXPECT_EQ(error.file(), file.string());
    EXPECT_EQ(error.line(), 3);
    EXPECT_NE(what(error).find("nothere"), std::string::npos) << what(error);
    EXPECT_NE(what(error).find("does not exist"), std::string::npos) << what(error);

    dir.write("system/dirInclude/.keep", "");
    const fs::path second = dir.write("system/other", "#include \"dirInclude\"\n");
    EXPECT_EQ(errorOf([&] { Dictionary::readFile(second); }).line(), 1);
}

TEST(Dictionary, IncludeCycleIsAnError)
{
    const TempDir dir;
    const fs::path a = dir.write("a", "x 1;\n#include \"b\"\n");
    dir.write("b", "y 1;\n\n#include \"a\"\n");
    const InputError error = errorOf([&] { Dictionary::readFile(a); });
    EXPECT_EQ(fs::path(error.file()), (dir.path() / "b").lexically_normal());
    EXPECT_EQ(error.line(), 3);
    EXPECT_NE(what(error).find("cycle"), std::string::npos) << what(error);

    const fs::path self = dir.write("self", "#include \"self\"\n");
    EXPECT_EQ(errorOf([&] { Dictionary::readFile(self); }).line(), 1);
}

TEST(Dictionary, SameFileMayBeIncludedTwice)
{
    const TempDir dir;
    const fs::path main = dir.write("main", "a { #include \"common\" }\nb { #include \"common\" }\n");
    dir.write("common", "v 3;\n");
    const Dictionary d = Dictionary::readFile(main);
    EXPECT_EQ(d.subDict("a").get<int>("v"), 3);
    EXPECT_EQ(d.subDict("b").get<int>("v"), 3);
}

TEST(Dictionary, ErrorsInsideIncludedFilesNameThatFile)
{
    const TempDir dir;
    const fs::path main = dir.write("main", "a 1;\n#include \"inc\"\n");
    dir.write("inc", "b 1;\nc (1 2;\n");
    const InputError error = errorOf([&] { Dictionary::readFile(main); });
    EXPECT_EQ(fs::path(error.file()), (dir.path() / "inc").lexically_normal());
    EXPECT_EQ(error.line(), 2);

    dir.write("brace", "b { c 1;\n");
    const fs::path unbalanced = dir.write("main2", "s {\n#include \"brace\"\n}\n");
    const InputError braceError = errorOf([&] { Dictionary::readFile(unbalanced); });
    EXPECT_EQ(fs::path(braceError.file()), (dir.path() / "brace").lexically_normal());
    EXPECT_EQ(braceError.line(), 1);
}

TEST(Dictionary, IncludeSyntaxErrors)
{
    EXPECT_EQ(parseError("a 1;\n#include nothere\n").line(), 2);
    EXPECT_EQ(parseError("a 1;\n#include\n").line(), 2);
    const InputError error = parseError("a 1;\nb #include \"x\";\n");
    EXPECT_EQ(error.line(), 2);
    EXPECT_NE(what(error).find("#include"), std::string::npos) << what(error);
}

TEST(Dictionary, UnknownDirectivesAreErrors)
{
    EXPECT_EQ(what(parseError("a 1;\n#includeEtc \"caseDicts/setConstraintTypes\"\n")),
              "system/controlDict:2: unknown directive '#includeEtc' (only #include is supported)");
    const InputError calc = parseError("a 1;\n\nb #calc \"$a*2\";\n");
    EXPECT_EQ(calc.line(), 3);
    EXPECT_NE(what(calc).find("#calc"), std::string::npos) << what(calc);
    EXPECT_EQ(parseError("#inputMode merge\n").line(), 1);
}

TEST(Dictionary, MissingOrUnreadableFile)
{
    const TempDir dir;
    const fs::path missing = dir.path() / "system/controlDict";
    const InputError error = errorOf([&] { Dictionary::readFile(missing); });
    EXPECT_EQ(error.file(), missing.string());
    EXPECT_EQ(what(error), missing.string() + ": cannot read file: it does not exist");
    const InputError directory = errorOf([&] { Dictionary::readFile(dir.path()); });
    EXPECT_NE(what(directory).find("is a directory"), std::string::npos) << what(directory);
}

// ---------------------------------------------------------------------------------------------
// Syntax errors

TEST(Dictionary, UnterminatedCommentAndString)
{
    InputError error = parseError("a 1;\n/* never\nclosed\n");
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.file(), "system/controlDict");
    EXPECT_NE(what(error).find("unterminated comment"), std::string::npos) << what(error);
    error = parseError("a 1;\nb \"open\n;\n");
    EXPECT_EQ(error.line(), 2);
    EXPECT_NE(what(error).find("unterminated string"), std::string::npos) << what(error);
}

TEST(Dictionary, UnexpectedCharacter)
{
    EXPECT_EQ(what(parseError("a 1;\nb @0 1;\n")), "system/controlDict:2: unexpected character '@'");
    EXPECT_EQ(parseError("a 1 / 2;\n").line(), 1);
}

TEST(Dictionary, UnbalancedBraces)
{
    InputError error = parseError("a 1;\nsub\n{\n    b 1;\n", "constant/p");
    EXPECT_EQ(what(error), "constant/p:3: unclosed '{' of dictionary 'constant/p/sub' (missing '}')");
    error = parseError("a 1;\n}\n");
    EXPECT_EQ(what(error), "system/controlDict:2: unexpected '}' (no matching '{')");
    EXPECT_EQ(parseError("a { }\n\n{ b 1; }\n").line(), 3); // a dictionary without a keyword
}

TEST(Dictionary, UnbalancedParentheses)
{
    InputError error = parseError("a 1;\nv\n(\n  (1 2 3)\n;\nb 2;\n");
    EXPECT_EQ(what(error), "system/controlDict:3: keyword 'v': unclosed '(' (missing ')')");
    error = parseError("a 1;\nv (1 2));\n");
    EXPECT_EQ(what(error), "system/controlDict:2: keyword 'v': unexpected ')' (no matching '(')");
    EXPECT_EQ(parseError("a 1;\nv (1 2\n").line(), 2);
    EXPECT_EQ(parseError("s { v (1 2 }\n").line(), 1);
    EXPECT_EQ(parseError("a 1;\n(1 2);\n").line(), 2);
}

TEST(Dictionary, MissingSemicolon)
{
    InputError error = parseError("a 1;\nendTime 10\n");
    EXPECT_EQ(what(error), "system/controlDict:2: keyword 'endTime': missing ';' at end of file");
    error = parseError("a 1;\nsub\n{\n    b 1\n}\n");
    EXPECT_EQ(error.line(), 4);
    EXPECT_NE(what(error).find("keyword 'b': missing ';'"), std::string::npos) << what(error);
    error = parseError("endTime 10\nsolver\n{\n}\n");
    EXPECT_EQ(error.line(), 1);
    EXPECT_NE(what(error).find("keyword 'endTime': missing ';'"), std::string::npos) << what(error);
    EXPECT_EQ(parseError("a 1;\nlast\n").line(), 2);
}

TEST(Dictionary, KeywordMustBeAWord)
{
    EXPECT_EQ(what(parseError("a 1;\n12 3;\n")), "system/controlDict:2: expected a keyword, found '12'");
}

// ---------------------------------------------------------------------------------------------
// Lookups, checks and messages

TEST(Dictionary, MissingKeyword)
{
    const Dictionary d = Dictionary::parse("a 1;\n\ndam\n{\n    k 1;\n}\n", "constant/porousProperties");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("endTime"); })),
              "constant/porousProperties: missing keyword 'endTime' in dictionary 'constant/porousProperties'");
    const Dictionary& dam = d.subDict("dam");
    const InputError error = errorOf([&] { dam.get<double>("porosity"); });
    EXPECT_EQ(what(error),
              "constant/porousProperties:4: missing keyword 'porosity' in dictionary 'constant/porousProperties/dam'");
    EXPECT_EQ(error.line(), 4);
    EXPECT_EQ(error.message(), "missing keyword 'porosity' in dictionary 'constant/porousProperties/dam'");
    EXPECT_EQ(errorOf([&] { d.subDict("nothing"); }).line(), 0);
    EXPECT_EQ(errorOf([&] { d.entry("nothing"); }).line(), 0);
    EXPECT_EQ(errorOf([&] { d.getNumbers("nothing", 3); }).line(), 0);
    EXPECT_EQ(errorOf([&] { d.getDictList("nothing"); }).line(), 0);
}

TEST(Dictionary, SubDictOfAValueIsAnError)
{
    const Dictionary d = Dictionary::parse("a 1;\nb 2;\n", "f");
    EXPECT_EQ(what(errorOf([&] { d.subDict("b"); })), "f:2: keyword 'b': expected a dictionary { ... }, found '2'");
}

TEST(Dictionary, CheckKeywordsSuggestsTheNearest)
{
    const Dictionary d =
        Dictionary::parse("endTime 1;\ndeltaT 1;\n\n\nwirteInterval 2;\nfoo 1;\n", "system/controlDict");
    const std::set<std::string> allowed{"endTime", "deltaT", "writeInterval"};
    EXPECT_EQ(what(errorOf([&] { d.checkKeywords(allowed); })),
              "system/controlDict:5: unknown keyword 'wirteInterval'; did you mean 'writeInterval'?");
    const Dictionary far = Dictionary::parse("endTime 1;\nsomethingElse 1;\n", "system/controlDict");
    EXPECT_EQ(what(errorOf([&] { far.checkKeywords(allowed); })),
              "system/controlDict:2: unknown keyword 'somethingElse'; valid keywords: deltaT, endTime, writeInterval");
    EXPECT_NO_THROW(Dictionary::parse("endTime 1; deltaT 2;", "f").checkKeywords(allowed));
    EXPECT_NO_THROW(Dictionary::parse("FoamFile { version 2.0; }\nendTime 1;", "f").checkKeywords(allowed));
}

TEST(Dictionary, CheckKeywordsInSubDictionaryNamesItsLine)
{
    const Dictionary d = Dictionary::parse("dam\n{\n    k 1;\n    porosty 0.3;\n}\n", "constant/porousProperties");
    const InputError error = errorOf([&] { d.subDict("dam").checkKeywords({"k", "porosity"}); });
    EXPECT_EQ(what(error), "constant/porousProperties:4: unknown keyword 'porosty'; did you mean 'porosity'?");
}

TEST(Dictionary, FailNamesEntryOrDictionary)
{
    const Dictionary d = Dictionary::parse("a 1;\nendTime -1;\nsub\n{\n}\n", "system/controlDict");
    EXPECT_EQ(what(errorOf([&] { d.fail("endTime", "must be positive"); })),
              "system/controlDict:2: keyword 'endTime': must be positive");
    EXPECT_EQ(what(errorOf([&] { d.subDict("sub").fail("x", "is required here"); })),
              "system/controlDict:4: keyword 'x': is required here");
    EXPECT_EQ(what(errorOf([&] { d.subDict("sub").fail("", "is empty"); })),
              "system/controlDict:4: dictionary 'system/controlDict/sub': is empty");
}

TEST(Dictionary, InputErrorFormats)
{
    EXPECT_STREQ(InputError("system/controlDict", 12, "bad").what(), "system/controlDict:12: bad");
    EXPECT_STREQ(InputError("system/controlDict", 0, "bad").what(), "system/controlDict: bad");
    EXPECT_STREQ(InputError("", 0, "bad").what(), "bad");
    const InputError error("f", 3, "m");
    EXPECT_EQ(error.file(), "f");
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.message(), "m");
    const std::runtime_error& base = error;
    EXPECT_STREQ(base.what(), "f:3: m");
}

TEST(Dictionary, NearestWord)
{
    const std::set<std::string> words{"endTime", "deltaT", "writeInterval"};
    EXPECT_EQ(seep::nearestWord("endtime", words), "endTime");
    EXPECT_EQ(seep::nearestWord("wirteInterval", words), "writeInterval");
    EXPECT_EQ(seep::nearestWord("deltaT", words), "deltaT");
    EXPECT_EQ(seep::nearestWord("completelyDifferent", words), "");
    EXPECT_EQ(seep::nearestWord("x", {}), "");
    EXPECT_EQ(seep::nearestWord("abcd", {"abcdefg"}), "abcdefg"); // 3 edits
    EXPECT_EQ(seep::nearestWord("abcd", {"abcdefgh"}), "");       // 4 edits
}

// ---------------------------------------------------------------------------------------------
// Building in code, copying

TEST(Dictionary, SetAddsOrReplacesEntries)
{
    Dictionary d = Dictionary::parse("a 1;\nb 2;\n", "system/controlDict");
    d.set("a", "5");
    d.set("c", "(1 2 3)");
    d.set("sub", "{ x 1; y $a; }");
    d.set("d", "$b");
    EXPECT_EQ(d.get<int>("a"), 5);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "sub", "d"}));
    EXPECT_EQ(d.getNumbers("c", 3), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.subDict("sub").get<int>("y"), 5);
    EXPECT_EQ(d.subDict("sub").name(), "system/controlDict/sub");
    EXPECT_EQ(d.get<int>("d"), 2);
    d.set("e", "abc");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("e"); })),
              "system/controlDict: keyword 'e': expected a number, found 'abc'");

    Dictionary empty;
    empty.set("n", "3");
    EXPECT_EQ(empty.get<int>("n"), 3);
    EXPECT_THROW(empty.set("n", "(1"), InputError);
    EXPECT_THROW(empty.set("n", "1; m 2"), InputError);
}

TEST(Dictionary, CopiesAndMovesSafely)
{
    Dictionary copy;
    {
        const Dictionary original = Dictionary::parse("a 1;\nsub { b $a; inner { c 3; } }\n", "f");
        copy = original;
        Dictionary moved = std::move(copy);
        copy = moved;
    }
    EXPECT_EQ(copy.subDict("sub").get<int>("b"), 1);
    EXPECT_EQ(copy.subDict("sub").subDict("inner").get<int>("c"), 3);
    Dictionary changed = copy;
    changed.set("a", "2");
    EXPECT_EQ(copy.get<int>("a"), 1);
    EXPECT_EQ(changed.get<int>("a"), 2);

    std::vector<Dictionary> many;
    for (int i = 0; i < 20; ++i) many.push_back(Dictionary::parse("k " + std::to_string(i) + ";", "f"));
    EXPECT_EQ(many[13].get<int>("k"), 13);
}

TEST(Dictionary, DimensionSetsAreTokens)
{
    // OpenFOAM's `dimensions [0 1 -2 0 0 0 0];` (constant/g) reads as one entry
    const Dictionary d = Dictionary::parse("dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n", "constant/g");
    EXPECT_EQ(d.entry("dimensions").tokens.size(), 9u);
    EXPECT_DOUBLE_EQ(d.getNumbers("value", 3)[1], -9.81);
}

TEST(Dictionary, EntriesUsedAsMacrosAreNotUnknownKeywords)
{
    const Dictionary d = Dictionary::parse("H1 10;\nlevl 3;\nblock { level $H1; }\n", "system/blockParticlesDict");
    // H1 is a user parameter (used as $H1); levl is a typo nobody refers to
    EXPECT_EQ(what([&] {
                  try
                  {
                      d.checkKeywords({"block"});
                  }
                  catch (const InputError& e)
                  {
                      return e;
                  }
                  return InputError("", 0, "no error");
              }()),
              "system/blockParticlesDict:2: unknown keyword 'levl'; valid keywords: block");
}

// Inputs that tests/fuzz/dictionaryFuzzer.C turned up: deep nesting overflowed the stack, macros
// that double at each line exhausted the memory, an #include of a device never ended.
TEST(Dictionary, NestingDeeperThan64LevelsIsAnError)
{
    std::string deep;
    for (int i = 0; i < 64; ++i) deep += "a { ";
    for (int i = 0; i < 64; ++i) deep += "} ";
    EXPECT_NO_THROW(Dictionary::parse(deep, "system/deepDict"));
    std::string tooDeep;
    for (int i = 0; i < 20000; ++i) tooDeep += "a {\n";
    EXPECT_EQ(what(parseError(tooDeep, "system/deepDict")),
              "system/deepDict:65: a dictionary nested deeper than 64 levels opens here (a missing '}'?)");
    // the same through dictionaries inside lists
    std::string inLists = "a (";
    for (int i = 0; i < 20000; ++i) inLists += " { b (";
    EXPECT_NE(what(parseError(inLists)).find("nested deeper than 64 levels"), std::string::npos);
}

TEST(Dictionary, MacrosThatExpandWithoutBoundAreAnError)
{
    std::string doubling = "a0 (1 2 3 4 5 6 7 8 9 10);\n";
    for (int i = 1; i < 30; ++i)
    {
        const std::string m = " $a" + std::to_string(i - 1);
        doubling += "a" + std::to_string(i) + " (" + m + m + m + m + ");\n";
    }
    EXPECT_EQ(what(parseError(doubling)),
              "system/controlDict:8: macro '$a6': macros in this file expand to more than 200000 tokens "
              "(a macro that copies itself, doubled at each level?)");
    std::string dicts = "d0 { x 1; y (1 2 3); }\n";
    for (int i = 1; i < 30; ++i)
    {
        const std::string m = " $d" + std::to_string(i - 1) + ";";
        dicts += "d" + std::to_string(i) + " { a" + m + " b" + m + " c" + m + " }\n";
    }
    EXPECT_NE(what(parseError(dicts)).find("expand to more than 200000 tokens"), std::string::npos);
}

TEST(Dictionary, IncludeOfADeviceIsAnError)
{
    EXPECT_EQ(what(parseError("#include \"/dev/zero\"\n")),
              "system/controlDict:1: cannot read included file '/dev/zero': it is not a regular file");
}

// A value that came from a macro says where the macro's text was written (reviewed 2026-12-14:
// the file was missing for an included macro, and a macro of a macro named the inner one).
TEST(Dictionary, AValueFromAMacroSaysWhereItWasWritten)
{
    const fs::path dir = fs::temp_directory_path() / "seepSphMacroOrigin";
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system/params") << "depth notANumber;\n";
    std::ofstream(dir / "system/caseDict") << "#include \"params\"\nd2 $depth;\nlevel $d2;\n";
    const Dictionary d = Dictionary::readFile(dir / "system/caseDict");
    const std::string message = what(errorOf([&] { d.get<double>("level"); }));
    EXPECT_EQ(message, (dir / "system/caseDict").string() +
                           ":3: keyword 'level': expected a number, found "
                           "'notANumber' (from $d2, " +
                           (dir / "system/params").string() + ":1)");
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// Physical quantities: `value`, `value [unit]`, `[dimension set] value`

namespace {

using seep::Dimension;

double quantity(const std::string& value, const Dimension& d)
{
    return Dictionary::parse("x " + value + ";\n", "constant/porousProperties").getQuantity("x", d);
}

std::string quantityError(const std::string& value, const Dimension& d, const std::string& keyword = "K")
{
    return what(errorOf([&] {
        Dictionary::parse("a 1;\n" + keyword + " " + value + ";\n", "constant/porousProperties")
            .getQuantity(keyword, d);
    }));
}

} // namespace

TEST(Dictionary, SlashInsideAWordIsPartOfIt)
{
    const Dictionary d = Dictionary::parse("a m/s;\nb kg/m3;\nc m/day// a comment\n;\nd x/*a comment*/;\n"
                                           "e 1/2;\nf a/b/c;\ng $a;\nh/i 3;\n",
                                           "f");
    const std::vector<std::pair<std::string, std::string>> words{
        {"a", "m/s"}, {"b", "kg/m3"}, {"c", "m/day"}, {"d", "x"}, {"e", "1/2"}, {"f", "a/b/c"}, {"g", "m/s"}};
    for (const auto& [key, text] : words)
    {
        ASSERT_EQ(d.entry(key).tokens.size(), 1u) << key;
        EXPECT_EQ(d.entry(key).tokens[0].type, seep::Token::Type::word) << key;
        EXPECT_EQ(d.get<std::string>(key), text) << key;
    }
    EXPECT_EQ(d.entry("c").where.line, 3);
    EXPECT_EQ(d.get<int>("h/i"), 3);
    // a '/' that does not follow a word's character is still no token
    EXPECT_EQ(what(parseError("a 1;\nb / 2;\n")), "system/controlDict:2: unexpected character '/'");
    EXPECT_EQ(what(parseError("a [/s];\n")), "system/controlDict:1: unexpected character '/'");
}

TEST(Dictionary, QuantityUnitsConvertToSI)
{
    using D = Dimension;
    const std::vector<std::tuple<std::string, Dimension, double>> cases{
        {"1 [m]", D::length, 1.0},
        {"1 [cm]", D::length, 0.01},
        {"1 [mm]", D::length, 0.001},
        {"1 [km]", D::length, 1000.0},
        {"1 [ft]", D::length, 0.3048},
        {"1 [in]", D::length, 0.0254},
        {"2 [ft]", D::length, 2 * 0.3048},
        {"1 [m/s]", D::velocity, 1.0},
        {"1 [cm/s]", D::velocity, 0.01},
        {"1 [mm/s]", D::velocity, 0.001},
        {"1 [m/min]", D::velocity, 1.0 / 60},
        {"1 [m/h]", D::velocity, 1.0 / 3600},
        {"1 [m/day]", D::velocity, 1.0 / 86400},
        {"0.864 [m/day]", D::velocity, 0.864 / 86400},
        {"1 [m/d]", D::velocity, 1.0 / 86400},
        {"1 [ft/s]", D::velocity, 0.3048},
        {"1 [ft/day]", D::velocity, 0.3048 / 86400},
        {"1 [ft/d]", D::velocity, 0.3048 / 86400},
        {"1 [m2]", D::area, 1.0},
        {"1 [cm2]", D::area, 1e-4},
        {"1 [mm2]", D::area, 1e-6},
        {"1 [darcy]", D::area, 9.869233e-13},
        {"2.5 [darcy]", D::area, 2.5 * 9.869233e-13},
        {"1 [mD]", D::area, 9.869233e-16},
        {"1000 [kg/m3]", D::density, 1000.0},
        {"2.65 [g/cm3]", D::density, 2650.0},
        {"2.65 [t/m3]", D::density, 2650.0},
        {"1 [Pa]", D::pressure, 1.0},
        {"101.325 [kPa]", D::pressure, 101325.0},
        {"1 [MPa]", D::pressure, 1e6},
        {"2.2 [GPa]", D::pressure, 2.2e9},
        {"1 [bar]", D::pressure, 1e5},
        {"1e-3 [Pa.s]", D::dynamicViscosity, 1e-3},
        {"1 [mPa.s]", D::dynamicViscosity, 1e-3},
        {"0.89 [cP]", D::dynamicViscosity, 0.89e-3},
        {"1 [s]", D::time, 1.0},
        {"5 [min]", D::time, 300.0},
        {"2 [h]", D::time, 7200.0},
        {"1 [day]", D::time, 86400.0},
        {"1 [d]", D::time, 86400.0},
        {"1 [year]", D::time, 365.25 * 86400},
        {"9.81 [m/s2]", D::acceleration, 9.81},
        {"981 [cm/s2]", D::acceleration, 9.81},
        {"32.174 [ft/s2]", D::acceleration, 32.174 * 0.3048},
        // a power of ten moves the decimal exponent: the same double as the SI value written out
        {"1e-3 [cm/s]", D::hydraulicConductivity, 1e-5},
        {"+1.5E+2 [mm]", D::length, 0.15},
        {"5. [cm]", D::length, 0.05},
        {".5 [km]", D::length, 500.0},
        {"-3 [cm]", D::length, -0.03},
        {"7e-2 [mm2]", D::permeability, 7e-8},
    };
    for (const auto& [text, dimension, si] : cases) EXPECT_EQ(quantity(text, dimension), si) << text;
    EXPECT_EQ(quantity("1 [year]", D::time), 31557600.0);
    EXPECT_EQ(quantity("1 [m/day]", D::velocity), 1.0 / 86400.0); // exactly as double arithmetic gives
}

TEST(Dictionary, UnitsOfEachDimension)
{
    using D = Dimension;
    using Names = std::vector<std::string>;
    EXPECT_EQ(seep::unitNames(D::length), (Names{"m", "cm", "mm", "km", "ft", "in"}));
    EXPECT_EQ(seep::unitNames(D::velocity),
              (Names{"m/s", "cm/s", "mm/s", "m/min", "m/h", "m/day", "m/d", "ft/s", "ft/day", "ft/d"}));
    EXPECT_EQ(seep::unitNames(D::hydraulicConductivity), seep::unitNames(D::velocity));
    EXPECT_EQ(seep::unitNames(D::area), (Names{"m2", "cm2", "mm2", "darcy", "mD"}));
    EXPECT_EQ(seep::unitNames(D::permeability), seep::unitNames(D::area));
    EXPECT_EQ(seep::unitNames(D::density), (Names{"kg/m3", "g/cm3", "t/m3"}));
    EXPECT_EQ(seep::unitNames(D::pressure), (Names{"Pa", "kPa", "MPa", "GPa", "bar"}));
    EXPECT_EQ(seep::unitNames(D::dynamicViscosity), (Names{"Pa.s", "mPa.s", "cP"}));
    EXPECT_EQ(seep::unitNames(D::time), (Names{"s", "min", "h", "day", "d", "year"}));
    EXPECT_EQ(seep::unitNames(D::acceleration), (Names{"m/s2", "cm/s2", "ft/s2"}));
    EXPECT_TRUE(seep::unitNames(D::dimensionless).empty());
    EXPECT_TRUE(D::velocity == D::hydraulicConductivity);
    EXPECT_TRUE(D::area != D::length);
}

TEST(Dictionary, BareQuantityIsSIAndReadsAsANumber)
{
    const Dictionary d = Dictionary::parse("K 1e-5;\nw abc;\nv (1 2);\nsub { }\n", "constant/porousProperties");
    EXPECT_EQ(d.getQuantity("K", Dimension::hydraulicConductivity), 1e-5);
    EXPECT_EQ(d.getQuantityOrDefault("K", Dimension::hydraulicConductivity, 2.0), 1e-5);
    EXPECT_EQ(d.getQuantityOrDefault("missing", Dimension::hydraulicConductivity, 2.0), 2.0);
    // the messages of get<double>
    EXPECT_EQ(what(errorOf([&] { d.getQuantity("w", Dimension::length); })),
              "constant/porousProperties:2: keyword 'w': expected a number, found 'abc'");
    EXPECT_EQ(what(errorOf([&] { d.getQuantity("v", Dimension::length); })),
              "constant/porousProperties:3: keyword 'v': expected a number, found '(1 2)'");
    EXPECT_EQ(what(errorOf([&] { d.getQuantity("sub", Dimension::length); })),
              "constant/porousProperties:4: keyword 'sub': expected a number, found a dictionary");
    EXPECT_EQ(what(errorOf([&] { d.getQuantity("missing", Dimension::length); })),
              "constant/porousProperties: missing keyword 'missing' in dictionary 'constant/porousProperties'");
    EXPECT_EQ(errorOf([&] { d.getQuantityOrDefault("w", Dimension::length, 1.0); }).line(), 2);
}

TEST(Dictionary, QuantityValueMayComeFromAMacro)
{
    const Dictionary d = Dictionary::parse("Ksand 1e-3;\nzone { K $Ksand [cm/s]; }\n", "constant/porousProperties");
    EXPECT_EQ(d.subDict("zone").getQuantity("K", Dimension::hydraulicConductivity), 1e-5);
}

TEST(Dictionary, OpenFOAMDimensionSets)
{
    const Dimension kinematicViscosity{{0, 2, -1, 0, 0, 0, 0}, "a kinematic viscosity"};
    EXPECT_EQ(quantity("[0 2 -1 0 0 0 0] 1e-06", kinematicViscosity), 1e-06);
    EXPECT_EQ(quantity("[1 -1 -1 0 0 0 0] 1e-3", Dimension::dynamicViscosity), 1e-3);
    EXPECT_EQ(quantity("[1 -1 -1 0 0] 1e-3", Dimension::dynamicViscosity), 1e-3); // the older five
    EXPECT_EQ(quantity("[1 -1 -1.0 0 0 0 0] 1e-3", Dimension::dynamicViscosity), 1e-3);
    EXPECT_EQ(quantity("[0 0 0 0 0 0 0] 0.4", Dimension::dimensionless), 0.4);
    EXPECT_EQ(quantity("[0 1 -1 0 0 0 0] 1e-5", Dimension::hydraulicConductivity), 1e-5);

    EXPECT_EQ(quantityError("[0 1 0 0 0 0 0] 1e-5", Dimension::hydraulicConductivity),
              "constant/porousProperties:2: keyword 'K': K is a velocity (hydraulic conductivity): dimensions "
              "[0 1 -1 0 0 0 0]; the dimension set [0 1 0 0 0 0 0] is a length");
    EXPECT_EQ(quantityError("[0 2 -1 0 0 0 0] 1e-6", Dimension::dynamicViscosity, "mu"),
              "constant/porousProperties:2: keyword 'mu': mu is a dynamic viscosity: dimensions "
              "[1 -1 -1 0 0 0 0]; the dimension set [0 2 -1 0 0 0 0] differs");
    EXPECT_EQ(quantityError("[0 1 -1 0 0] 1e-5", Dimension::dimensionless, "porosity"),
              "constant/porousProperties:2: keyword 'porosity': porosity is dimensionless: dimensions "
              "[0 0 0 0 0 0 0]; the dimension set [0 1 -1 0 0] is a velocity");
    EXPECT_EQ(quantityError("[0 1 -1 0 0 0 1e400] 1e-5", Dimension::hydraulicConductivity),
              "constant/porousProperties:2: keyword 'K': K is a velocity (hydraulic conductivity): dimensions "
              "[0 1 -1 0 0 0 0]; the dimension set [0 1 -1 0 0 0 1e400] differs");
    EXPECT_EQ(quantityError("[0 1 -1] 1e-5", Dimension::hydraulicConductivity),
              "constant/porousProperties:2: keyword 'K': a dimension set holds the 7 (or 5) exponents of kg m s K "
              "mol A cd, found '[0 1 -1]'");
    EXPECT_EQ(quantityError("[0 1 x 0 0 0 0] 1e-5", Dimension::hydraulicConductivity),
              "constant/porousProperties:2: keyword 'K': a dimension set holds the 7 (or 5) exponents of kg m s K "
              "mol A cd, found '[0 1 x 0 0 0 0]'");
    EXPECT_EQ(quantityError("[m/s] 1e-5", Dimension::hydraulicConductivity),
              "constant/porousProperties:2: keyword 'K': the unit goes after the value: '1e-5 [m/s]', found "
              "'[m/s] 1e-5'");
}

TEST(Dictionary, QuantityUnitErrors)
{
    const Dimension& K = Dimension::hydraulicConductivity;
    EXPECT_EQ(quantityError("1e-3 [cm/sec]", K),
              "constant/porousProperties:2: keyword 'K': unknown unit [cm/sec]; did you mean 'cm/s'? (units of a "
              "velocity (hydraulic conductivity): m/s, cm/s, mm/s, m/min, m/h, m/day, m/d, ft/s, ft/day, ft/d)");
    EXPECT_EQ(quantityError("1 [furlong/fortnight]", K),
              "constant/porousProperties:2: keyword 'K': unknown unit [furlong/fortnight] (units of a velocity "
              "(hydraulic conductivity): m/s, cm/s, mm/s, m/min, m/h, m/day, m/d, ft/s, ft/day, ft/d)");
    EXPECT_EQ(quantityError("1 [md]", Dimension::permeability, "k"),
              "constant/porousProperties:2: keyword 'k': unknown unit [md]; did you mean 'mD'? (units of an area "
              "(intrinsic permeability): m2, cm2, mm2, darcy, mD)");
    EXPECT_EQ(quantityError("1 [KPA]", Dimension::pressure, "B"), // the same but for case first
              "constant/porousProperties:2: keyword 'B': unknown unit [KPA]; did you mean 'kPa'? (units of a "
              "pressure: Pa, kPa, MPa, GPa, bar)");
    EXPECT_EQ(quantityError("1e-5 [m]", K),
              "constant/porousProperties:2: keyword 'K': K is a velocity (hydraulic conductivity): [m] is a length; "
              "use m/s, cm/s, mm/s, m/min, m/h, m/day, m/d, ft/s, ft/day, ft/d");
    EXPECT_EQ(quantityError("1 [darcy]", Dimension::length, "D50"),
              "constant/porousProperties:2: keyword 'D50': D50 is a length: [darcy] is an area; use m, cm, mm, km, "
              "ft, in");
    EXPECT_EQ(quantityError("0.3 [m]", Dimension::dimensionless, "porosity"),
              "constant/porousProperties:2: keyword 'porosity': porosity is dimensionless: [m] is a length; write "
              "the number alone");
    EXPECT_EQ(quantityError("0.3 [percent]", Dimension::dimensionless, "porosity"),
              "constant/porousProperties:2: keyword 'porosity': unknown unit [percent]; porosity is dimensionless: "
              "write the number alone");
}

TEST(Dictionary, MalformedQuantities)
{
    const Dimension& K = Dimension::hydraulicConductivity;
    const std::string expected = "expected 'value', 'value [unit]' or '[dimension set] value', ";
    EXPECT_EQ(quantityError("1e-5 [m/s", K),
              "constant/porousProperties:2: keyword 'K': unclosed '[' (missing ']'), found '1e-5 [m/s'");
    EXPECT_EQ(quantityError("1e-5 m/s]", K),
              "constant/porousProperties:2: keyword 'K': unexpected ']' (no matching '['), found '1e-5 m/s]'");
    EXPECT_EQ(quantityError("1e-5 ] m/s [", K),
              "constant/porousProperties:2: keyword 'K': unexpected ']' (no matching '['), found '1e-5] m/s ['");
    for (const std::string value :
         {"1e-5 []", "1e-5 [m s]", "1e-5 [m/s] [s]", "abc [m/s]", "[0 1 -1 0 0 0 0]", "1e-5 [0 1 -1 0 0 0 0]",
          "[0 1 -1 0 0 0 0] 1e-5 [m/s]", "1e-5 2 [m/s]", "(1e-5) [m/s]", "1e-5 [[m/s]]", "[[0 1 -1 0 0 0 0]] 1e-5",
          "1e-5 [\"m/s\"]", "[0 1 -1 0 0 0 0] abc"})
    {
        const Dictionary d = Dictionary::parse("a 1;\nK " + value + ";\n", "constant/porousProperties");
        EXPECT_EQ(quantityError(value, K), "constant/porousProperties:2: keyword 'K': " + expected + d.foundText("K"))
            << value;
    }
    EXPECT_EQ(quantityError("1e-5 [m s]", K),
              "constant/porousProperties:2: keyword 'K': " + expected + "found '1e-5 [m s]'");
    EXPECT_EQ(quantityError("1e308 [km]", Dimension::length, "D50"),
              "constant/porousProperties:2: keyword 'D50': out of range for a number, found '1e308 [km]'");
    EXPECT_EQ(quantityError("1e999 [m]", Dimension::length, "D50"),
              "constant/porousProperties:2: keyword 'D50': out of range for a number, found '1e999 [m]'");
    EXPECT_EQ(quantityError("1e999999999999 [cm]", Dimension::length, "D50"),
              "constant/porousProperties:2: keyword 'D50': out of range for a number, found '1e999999999999 [cm]'");
    EXPECT_EQ(quantityError("1e305 [year]", Dimension::time, "endTime"),
              "constant/porousProperties:2: keyword 'endTime': out of range for a number, found '1e305 [year]'");
    EXPECT_EQ(quantityError("[0 1 -1 0 0 0 0] 1e999", K),
              "constant/porousProperties:2: keyword 'K': out of range for a number, found '[0 1 -1 0 0 0 0] 1e999'");
}

TEST(Dictionary, VectorQuantities)
{
    const auto g = [](const std::string& value) {
        return Dictionary::parse("value " + value + ";\n", "constant/g")
            .getVectorQuantity("value", 3, Dimension::acceleration);
    };
    EXPECT_EQ(g("(0 -9.81 0)"), (std::vector<double>{0, -9.81, 0}));
    EXPECT_EQ(g("(0 -981 0) [cm/s2]"), (std::vector<double>{0, -9.81, 0}));
    EXPECT_EQ(g("[0 1 -2 0 0 0 0] (0 -9.81 0)"), (std::vector<double>{0, -9.81, 0}));
    EXPECT_EQ(g("(0 -32.174 0) [ft/s2]"), (std::vector<double>{0, -32.174 * 0.3048, 0}));
    EXPECT_EQ(what(errorOf([&] { g("(0 -9.81 0) [m/s]"); })),
              "constant/g:1: keyword 'value': value is an acceleration: [m/s] is a velocity; use m/s2, cm/s2, ft/s2");
    EXPECT_EQ(what(errorOf([&] { g("(0 -9.81) [m/s2]"); })),
              "constant/g:1: keyword 'value': expected '(x y z)', '(x y z) [unit]' or '[dimension set] (x y z)', "
              "found '(0 -9.81) [m/s2]'");
    EXPECT_EQ(what(errorOf([&] { g("(0 -9.81)"); })),
              "constant/g:1: keyword 'value': expected a vector of 3 numbers (x y z), found '(0 -9.81)'");
}

// Entries read as plain numbers refuse a unit rather than drop it.
TEST(Dictionary, PlainReadsTakeNoUnit)
{
    const Dictionary d = Dictionary::parse("x 1e-5 [m/s];\nn 3 [s];\ng (0 -9.81 0) [m/s2];\nt [0 0 1 0 0 0 0] 10;\n",
                                           "system/controlDict");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("x"); })),
              "system/controlDict:1: keyword 'x' takes no unit: expected a number, found '1e-5 [m/s]'");
    EXPECT_EQ(what(errorOf([&] { d.getOrDefault<int>("n", 1); })),
              "system/controlDict:2: keyword 'n' takes no unit: expected an integer, found '3 [s]'");
    EXPECT_EQ(what(errorOf([&] { d.getNumbers("g", 3); })),
              "system/controlDict:3: keyword 'g' takes no unit: expected a vector of 3 numbers (x y z), found "
              "'(0 -9.81 0) [m/s2]'");
    EXPECT_EQ(what(errorOf([&] { d.get<double>("t"); })),
              "system/controlDict:4: keyword 't' takes no unit: expected a number, found '[0 0 1 0 0 0 0] 10'");
    EXPECT_EQ(d.getQuantity("t", Dimension::time), 10.0);
}

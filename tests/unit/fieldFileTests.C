// Tests of seepIO: OpenFOAM-style field files, timeName, atomic writes, .vtp and .pvd output.
#include "Dictionary.H"
#include "FieldFile.H"
#include "VtkWriter.H"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#if __has_include(<vtkXMLCollectionReader.h>)
#include <vtkXMLCollectionReader.h>
#define SEEP_HAVE_COLLECTION_READER 1
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using seep::Vector3;

namespace {

class FieldFileTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("seepFieldFileTests_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path path(const std::string& name) const { return dir_ / name; }

    fs::path writeText(const std::string& name, const std::string& text) const
    {
        const fs::path p = path(name);
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }

    // Names of all entries of a directory (to check that no temporary file is left behind).
    static std::vector<std::string> listing(const fs::path& dir)
    {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path dir_;
};

std::string readText(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::uint64_t bits(double v)
{
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

// Random finite doubles over the whole range of bit patterns plus awkward special values.
std::vector<double> awkwardDoubles(std::size_t n, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::vector<double> v = {0.0,
                             -0.0,
                             0.1 + 0.2,
                             1.0 / 3.0,
                             -2.0 / 3.0,
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             1.2345e-310,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest(),
                             std::numeric_limits<double>::epsilon(),
                             1e22,
                             9007199254740993.0,
                             123456789012345678.0};
    std::uniform_real_distribution<double> uniform(-1e3, 1e3);
    while (v.size() < n)
    {
        double d;
        if (v.size() % 2)
        {
            const std::uint64_t b = rng();
            std::memcpy(&d, &b, sizeof d);
            if (!std::isfinite(d)) continue;
        }
        else
        {
            d = uniform(rng);
        }
        v.push_back(d);
    }
    return v;
}

// Runs `f`, expects a seep::InputError naming `file` and `line`; returns its message.
template<class F>
std::string expectInputError(F f, const fs::path& file, int line)
{
    try
    {
        f();
    }
    catch (const seep::InputError& e)
    {
        EXPECT_EQ(e.file(), file.string()) << e.what();
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        return e.message();
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "expected seep::InputError, got: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected seep::InputError, nothing was thrown";
    return {};
}

const char* const header3 = "FoamFile\n"
                            "{\n"
                            "    version     2.0;\n"
                            "    format      ascii;\n"
                            "    class       %s;\n"
                            "    location    \"0\";\n"
                            "    object      f;\n"
                            "}\n"; // 8 lines

std::string headerOf(const std::string& cls)
{
    char buf[512];
    std::snprintf(buf, sizeof buf, header3, cls.c_str());
    return buf;
}

} // namespace

// ------------------------------------------------------------------------------------------
// Field files

TEST_F(FieldFileTest, WritesOpenFoamLayout)
{
    const fs::path f = path("0.5/U");
    seep::writeVectorField(f, "0.5", {{0, 0.5, 0}, {1, 2, 3}, {4, 5, 6}}, 12);
    EXPECT_EQ(readText(f), "// seepSph\n"
                           "FoamFile\n"
                           "{\n"
                           "    version     2.0;\n"
                           "    format      ascii;\n"
                           "    class       vectorField;\n"
                           "    location    \"0.5\";\n"
                           "    object      U;\n"
                           "}\n"
                           "// * * * //\n"
                           "3\n"
                           "(\n"
                           "(0 0.5 0)\n"
                           "(1 2 3)\n"
                           "(4 5 6)\n"
                           ")\n");
}

TEST_F(FieldFileTest, ScalarRoundTrip)
{
    const std::vector<double> v = {0.0, 1.5, -2.25, 1e-5, 3e10};
    seep::writeScalarField(path("0/p"), "0", v, 12);
    EXPECT_EQ(seep::readScalarField(path("0/p")), v);
}

TEST_F(FieldFileTest, PrecisionLimitsDigits)
{
    seep::writeScalarField(path("p"), "0", {1.0 / 3.0, 2.0 / 3.0}, 6);
    const auto r = seep::readScalarField(path("p"));
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0], 0.333333);
    EXPECT_EQ(r[1], 0.666667);
    EXPECT_NE(readText(path("p")).find("\n0.333333\n"), std::string::npos);
}

TEST_F(FieldFileTest, ScalarPrecision17IsBitwiseExact)
{
    const auto v = awkwardDoubles(20000, 1);
    seep::writeScalarField(path("1/rho"), "1", v, 17);
    const auto r = seep::readScalarField(path("1/rho"));
    ASSERT_EQ(r.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        ASSERT_EQ(bits(r[i]), bits(v[i])) << "entry " << i << ": " << v[i];
    }
}

TEST_F(FieldFileTest, VectorPrecision17IsBitwiseExact)
{
    const auto d = awkwardDoubles(30000, 2);
    std::vector<Vector3> v(d.size() / 3);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
    seep::writeVectorField(path("U"), "2.5", v, 17);
    const auto r = seep::readVectorField(path("U"));
    ASSERT_EQ(r.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        for (int k = 0; k < 3; ++k) ASSERT_EQ(bits(r[i][k]), bits(v[i][k])) << i << " " << k;
    }
}

TEST_F(FieldFileTest, LabelRoundTrip)
{
    const std::vector<long> v = {
        0, 1, -1, 42, 2147483648L, std::numeric_limits<long>::max(), std::numeric_limits<long>::min()};
    seep::writeLabelField(path("0/id"), "0", v);
    EXPECT_EQ(seep::readLabelField(path("0/id")), v);
    EXPECT_NE(readText(path("0/id")).find("class       labelField;"), std::string::npos);
}

TEST_F(FieldFileTest, EmptyFields)
{
    seep::writeScalarField(path("s"), "0", {}, 12);
    seep::writeVectorField(path("v"), "0", {}, 12);
    seep::writeLabelField(path("l"), "0", {});
    EXPECT_TRUE(seep::readScalarField(path("s")).empty());
    EXPECT_TRUE(seep::readVectorField(path("v")).empty());
    EXPECT_TRUE(seep::readLabelField(path("l")).empty());
    // OpenFOAM's own way of writing an empty list
    writeText("e", headerOf("scalarField") + "0()\n");
    EXPECT_TRUE(seep::readScalarField(path("e")).empty());
}

TEST_F(FieldFileTest, LargeFieldRoundTrip)
{
    const std::size_t n = 1000000;
    std::vector<Vector3> v(n);
    std::vector<double> s(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        v[i] = {i * 1e-3, -0.5 * i, 1.0 / (i + 1)};
        s[i] = std::sqrt(double(i));
    }
    seep::writeVectorField(path("U"), "0", v, 17);
    seep::writeScalarField(path("p"), "0", s, 17);
    EXPECT_EQ(seep::readVectorField(path("U")), v);
    EXPECT_EQ(seep::readScalarField(path("p")), s);
}

TEST_F(FieldFileTest, CommentsAndLayoutVariants)
{
    const fs::path f = writeText("c", "/*--------------------------------*- C++ -*---------------------*\\\n"
                                      "  =========                 |\n"
                                      "  \\\\      /  F ield         | OpenFOAM banner\n"
                                      "\\*---------------------------------------------------------------*/\n"
                                      "FoamFile // the header\n"
                                      "{\n"
                                      "    version 2.0; /* inline */ format ascii;\n"
                                      "    class vectorField; // trailing\n"
                                      "    location \"0\";\n"
                                      "    object c;\n"
                                      "}\n"
                                      "// * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
                                      "\n"
                                      "2 // size\n"
                                      "(\n"
                                      "  ( 1 /* x */ -2.5e-3\t+3 ) // first\r\n"
                                      "/* a comment\n   over lines */ (4 5 6)\n"
                                      ")\n"
                                      "\n"
                                      "// ************************************************************* //\n");
    const auto r = seep::readVectorField(f);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0], (Vector3{1, -2.5e-3, 3}));
    EXPECT_EQ(r[1], (Vector3{4, 5, 6}));

    writeText("oneLine", headerOf("labelField") + "3(1 -2 3)");
    EXPECT_EQ(seep::readLabelField(path("oneLine")), (std::vector<long>{1, -2, 3}));

    writeText("uniform", headerOf("scalarField") + "4{2.5}\n");
    EXPECT_EQ(seep::readScalarField(path("uniform")), (std::vector<double>(4, 2.5)));

    writeText("uniformVec", headerOf("vectorField") + "2{(1 2 3)}\n");
    EXPECT_EQ(seep::readVectorField(path("uniformVec")), (std::vector<Vector3>(2, Vector3{1, 2, 3})));
}

TEST_F(FieldFileTest, ErrorWrongClass)
{
    seep::writeVectorField(path("U"), "0", {{1, 2, 3}}, 12);
    // line 1 is "// seepSph", class is on line 6
    const auto msg = expectInputError([&] { seep::readScalarField(path("U")); }, path("U"), 6);
    EXPECT_NE(msg.find("vectorField"), std::string::npos) << msg;
    EXPECT_NE(msg.find("scalarField"), std::string::npos) << msg;
    expectInputError([&] { seep::readLabelField(path("U")); }, path("U"), 6);
}

TEST_F(FieldFileTest, ErrorMissingHeaderOrClass)
{
    writeText("noHeader", "\n2\n(\n1\n2\n)\n");
    expectInputError([&] { seep::readScalarField(path("noHeader")); }, path("noHeader"), 2);
    writeText("noClass", "FoamFile\n{\n    version 2.0;\n}\n0()\n");
    expectInputError([&] { seep::readScalarField(path("noClass")); }, path("noClass"), 1);
    writeText("binary", "FoamFile\n{\n    format binary;\n    class scalarField;\n}\n0()\n");
    expectInputError([&] { seep::readScalarField(path("binary")); }, path("binary"), 3);
}

TEST_F(FieldFileTest, ErrorCountMismatch)
{
    // header: lines 1-8; size on 9, '(' on 10, entries from 11
    writeText("fewer", headerOf("scalarField") + "3\n(\n1\n2\n)\n");
    auto msg = expectInputError([&] { seep::readScalarField(path("fewer")); }, path("fewer"), 13);
    EXPECT_NE(msg.find("count mismatch"), std::string::npos) << msg;

    writeText("more", headerOf("labelField") + "2\n(\n1\n2\n3\n)\n");
    msg = expectInputError([&] { seep::readLabelField(path("more")); }, path("more"), 13);
    EXPECT_NE(msg.find("count mismatch"), std::string::npos) << msg;

    writeText("moreVec", headerOf("vectorField") + "1\n(\n(1 2 3)\n(4 5 6)\n)\n");
    expectInputError([&] { seep::readVectorField(path("moreVec")); }, path("moreVec"), 12);
}

TEST_F(FieldFileTest, ErrorBadNumber)
{
    writeText("bad", headerOf("scalarField") + "3\n(\n1\n2.5x\n3\n)\n");
    auto msg = expectInputError([&] { seep::readScalarField(path("bad")); }, path("bad"), 12);
    EXPECT_NE(msg.find("2.5x"), std::string::npos) << msg;

    writeText("bad2", headerOf("scalarField") + "2\n(\n1.2.3\n4\n)\n");
    expectInputError([&] { seep::readScalarField(path("bad2")); }, path("bad2"), 11);

    writeText("word", headerOf("vectorField") + "1\n(\n(1 two 3)\n)\n");
    expectInputError([&] { seep::readVectorField(path("word")); }, path("word"), 11);

    writeText("twoComponents", headerOf("vectorField") + "1\n(\n(1 2)\n)\n");
    expectInputError([&] { seep::readVectorField(path("twoComponents")); }, path("twoComponents"), 11);

    writeText("fraction", headerOf("labelField") + "1\n(\n1.5\n)\n");
    expectInputError([&] { seep::readLabelField(path("fraction")); }, path("fraction"), 11);

    writeText("badSize", headerOf("labelField") + "two\n(\n)\n");
    expectInputError([&] { seep::readLabelField(path("badSize")); }, path("badSize"), 9);

    writeText("overflow", headerOf("scalarField") + "1\n(\n1e999\n)\n");
    expectInputError([&] { seep::readScalarField(path("overflow")); }, path("overflow"), 11);
}

TEST_F(FieldFileTest, ErrorMissingClosingParenthesis)
{
    writeText("open", headerOf("scalarField") + "2\n(\n1\n2\n");
    auto msg = expectInputError([&] { seep::readScalarField(path("open")); }, path("open"), 12);
    EXPECT_NE(msg.find("')'"), std::string::npos) << msg;

    writeText("truncated", headerOf("scalarField") + "3\n(\n1\n2");
    expectInputError([&] { seep::readScalarField(path("truncated")); }, path("truncated"), 12);

    writeText("vecOpen", headerOf("vectorField") + "1\n(\n(1 2 3\n)\n");
    expectInputError([&] { seep::readVectorField(path("vecOpen")); }, path("vecOpen"), 12);
}

TEST_F(FieldFileTest, ErrorOtherMalformedInput)
{
    writeText("comment", headerOf("scalarField") + "1\n(\n/* never closed\n1\n)\n");
    expectInputError([&] { seep::readScalarField(path("comment")); }, path("comment"), 11);

    writeText("trailing", headerOf("scalarField") + "1\n(\n1\n)\nextra\n");
    expectInputError([&] { seep::readScalarField(path("trailing")); }, path("trailing"), 13);

    writeText("empty", "");
    expectInputError([&] { seep::readScalarField(path("empty")); }, path("empty"), 1);

    writeText("headerOpen", "FoamFile\n{\n    class scalarField;\n");
    expectInputError([&] { seep::readScalarField(path("headerOpen")); }, path("headerOpen"), 3);
}

TEST_F(FieldFileTest, ErrorMissingFile)
{
    const fs::path f = path("0/doesNotExist");
    try
    {
        seep::readVectorField(f);
        FAIL() << "no exception";
    }
    catch (const seep::InputError& e)
    {
        EXPECT_EQ(e.file(), f.string());
        EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos);
    }
}

// ------------------------------------------------------------------------------------------
// timeName and atomic writes

TEST(TimeName, OpenFoamStyle)
{
    EXPECT_EQ(seep::timeName(0.0), "0");
    EXPECT_EQ(seep::timeName(-0.0), "0");
    EXPECT_EQ(seep::timeName(0.5), "0.5");
    EXPECT_EQ(seep::timeName(12.25), "12.25");
    EXPECT_EQ(seep::timeName(1e-5), "1e-05");
    EXPECT_EQ(seep::timeName(0.1 + 0.2), "0.3");
    EXPECT_EQ(seep::timeName(1.0), "1");
    EXPECT_EQ(seep::timeName(100.0), "100");
    EXPECT_EQ(seep::timeName(1e6), "1000000");
    EXPECT_EQ(seep::timeName(1e12), "1e+12");
    EXPECT_EQ(seep::timeName(0.0001), "0.0001");
    EXPECT_EQ(seep::timeName(-0.25), "-0.25");
    EXPECT_EQ(seep::timeName(0.1 + 0.2, 17), "0.30000000000000004");
    EXPECT_EQ(seep::timeName(0.123456789, 6), "0.123457");
    EXPECT_EQ(seep::timeName(2.0 / 3.0, 3), "0.667");
}

TEST_F(FieldFileTest, AtomicWriteLeavesNoTemporary)
{
    const fs::path f = path("sub/dir/file.txt"); // missing directories are created
    seep::writeFileAtomically(f, "first\n");
    EXPECT_EQ(readText(f), "first\n");
    seep::writeFileAtomically(f, "second\n");
    EXPECT_EQ(readText(f), "second\n");
    EXPECT_EQ(listing(f.parent_path()), (std::vector<std::string>{"file.txt"}));

    seep::writeScalarField(path("0/p"), "0", {1, 2}, 12);
    seep::writeVectorField(path("0/U"), "0", {{1, 2, 3}}, 12);
    seep::writeLabelField(path("0/id"), "0", {7});
    EXPECT_EQ(listing(path("0")), (std::vector<std::string>{"U", "id", "p"}));
}

TEST_F(FieldFileTest, AtomicWriteFailureThrows)
{
    writeText("plainFile", "x");
    EXPECT_THROW(seep::writeFileAtomically(path("plainFile/sub"), "text"), std::runtime_error);
}

// ------------------------------------------------------------------------------------------
// VTK output

namespace {

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& file)
{
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0u);
    return reader->GetOutput();
}

struct Sample
{
    std::vector<Vector3> x;
    std::vector<double> p;
    std::vector<Vector3> U;
    std::vector<long> id;

    explicit Sample(std::size_t n, double shift = 0.0)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            x.push_back({i + shift, 0.5 * i, -1.0 * i});
            p.push_back(1.0 / (i + 1) + shift);
            U.push_back({std::sqrt(double(i)), 1e-300, -3.0});
            id.push_back(static_cast<long>(i) * 5000000000L - 7);
        }
    }
    seep::VtkPointData data() const
    {
        seep::VtkPointData d;
        d.size = x.size();
        d.points = [this](std::size_t i) { return x[i]; };
        d.scalars = {{"p", [this](std::size_t i) { return p[i]; }}};
        d.vectors = {{"U", [this](std::size_t i) { return U[i]; }}};
        d.labels = {{"id", [this](std::size_t i) { return id[i]; }}};
        return d;
    }
};

// timestep and file attributes of the DataSet elements of a .pvd file, via VTK's XML parser.
std::vector<std::pair<double, std::string>> parsePvd(const fs::path& pvd)
{
    auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
    parser->SetFileName(pvd.c_str());
    EXPECT_EQ(parser->Parse(), 1) << pvd;
    std::vector<std::pair<double, std::string>> entries;
    vtkXMLDataElement* root = parser->GetRootElement();
    if (!root)
    {
        ADD_FAILURE() << "no root element in " << pvd;
        return entries;
    }
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection)
    {
        ADD_FAILURE() << "no Collection element in " << pvd;
        return entries;
    }
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
    {
        vtkXMLDataElement* ds = collection->GetNestedElement(i);
        EXPECT_STREQ(ds->GetName(), "DataSet");
        double t = 0;
        EXPECT_EQ(ds->GetScalarAttribute("timestep", t), 1);
        entries.emplace_back(t, ds->GetAttribute("file"));
    }
    return entries;
}

} // namespace

TEST_F(FieldFileTest, VtpRoundTripWithVtkReader)
{
    const Sample s(7);
    const fs::path f = path("VTK/particles.vtp");
    seep::writeVtp(f, s.data());
    EXPECT_EQ(listing(path("VTK")), (std::vector<std::string>{"particles.vtp"}));

    const std::string text = readText(f);
    EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(text.find("vtkZLibDataCompressor"), std::string::npos);

    auto poly = readVtp(f);
    ASSERT_TRUE(poly);
    ASSERT_EQ(poly->GetNumberOfPoints(), 7);
    EXPECT_EQ(poly->GetNumberOfVerts(), 7);
    EXPECT_EQ(poly->GetNumberOfCells(), 7);
    for (vtkIdType i = 0; i < 7; ++i)
    {
        double x[3];
        poly->GetPoint(i, x);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(x[k], s.x[i][k]);
    }
    vtkPointData* pd = poly->GetPointData();
    ASSERT_EQ(pd->GetNumberOfArrays(), 3);
    vtkDataArray* p = pd->GetArray("p");
    vtkDataArray* U = pd->GetArray("U");
    vtkDataArray* id = pd->GetArray("id");
    ASSERT_TRUE(p && U && id);
    EXPECT_EQ(p->GetNumberOfComponents(), 1);
    EXPECT_EQ(U->GetNumberOfComponents(), 3);
    EXPECT_EQ(id->GetNumberOfComponents(), 1);
    EXPECT_EQ(p->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(U->GetDataType(), VTK_DOUBLE);
    EXPECT_TRUE(id->GetDataType() == VTK_LONG_LONG || id->GetDataType() == VTK_LONG) << id->GetDataTypeAsString();
    for (vtkIdType i = 0; i < 7; ++i)
    {
        EXPECT_EQ(p->GetComponent(i, 0), s.p[i]);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(U->GetComponent(i, k), s.U[i][k]);
        EXPECT_EQ(static_cast<long>(id->GetVariantValue(i).ToLongLong()), s.id[i]);
    }
}

TEST_F(FieldFileTest, VtpManyBlocksWithVtkReader)
{
    // Arrays over several 32 KiB compression blocks: 4096 scalars fill exactly one block (no
    // partial last block), 4096 vectors three; 5000 leave partial blocks.
    for (std::size_t n : {std::size_t(4096), std::size_t(5000)})
    {
        const Sample s(n, 0.25);
        const fs::path f = path("VTK/many" + std::to_string(n) + ".vtp");
        seep::writeVtp(f, s.data());
        auto poly = readVtp(f);
        ASSERT_TRUE(poly);
        ASSERT_EQ(poly->GetNumberOfPoints(), vtkIdType(n));
        ASSERT_EQ(poly->GetNumberOfVerts(), vtkIdType(n));
        vtkDataArray* p = poly->GetPointData()->GetArray("p");
        vtkDataArray* U = poly->GetPointData()->GetArray("U");
        vtkDataArray* id = poly->GetPointData()->GetArray("id");
        ASSERT_TRUE(p && U && id);
        std::size_t wrong = 0;
        for (vtkIdType i = 0; i < vtkIdType(n); ++i)
        {
            double x[3];
            poly->GetPoint(i, x);
            for (int k = 0; k < 3; ++k) wrong += x[k] != s.x[i][k] || U->GetComponent(i, k) != s.U[i][k];
            wrong += p->GetComponent(i, 0) != s.p[i];
            wrong += static_cast<long>(id->GetVariantValue(i).ToLongLong()) != s.id[i];
        }
        EXPECT_EQ(wrong, 0u) << n << " points";
        // the last vertex cell holds the last point only
        vtkIdType count = 0;
        const vtkIdType* ids = nullptr;
        poly->GetVerts()->GetCellAtId(vtkIdType(n) - 1, count, ids);
        ASSERT_EQ(count, 1);
        EXPECT_EQ(ids[0], vtkIdType(n) - 1);
    }
}

TEST_F(FieldFileTest, VtpEmptyAndPointsOnly)
{
    seep::writeVtp(path("empty.vtp"), seep::VtkPointData{});
    auto poly = readVtp(path("empty.vtp"));
    ASSERT_TRUE(poly);
    EXPECT_EQ(poly->GetNumberOfPoints(), 0);

    seep::VtkPointData d;
    d.size = 1;
    d.points = [](std::size_t) { return Vector3{1, 2, 3}; };
    seep::writeVtp(path("one.vtp"), d);
    poly = readVtp(path("one.vtp"));
    ASSERT_EQ(poly->GetNumberOfPoints(), 1);
    EXPECT_EQ(poly->GetNumberOfVerts(), 1);
    EXPECT_EQ(poly->GetPointData()->GetNumberOfArrays(), 0);
}

TEST_F(FieldFileTest, VtpRejectsInconsistentArrays)
{
    const Sample s(3);
    seep::VtkPointData d = s.data();
    d.scalars.push_back({"empty", {}}); // a column without values
    EXPECT_THROW(seep::writeVtp(path("bad.vtp"), d), std::invalid_argument);
    d = s.data();
    d.scalars.push_back({"", [](std::size_t) { return 0.0; }}); // without a name
    EXPECT_THROW(seep::writeVtp(path("bad.vtp"), d), std::invalid_argument);
    d = s.data();
    d.scalars.push_back({"U", d.scalars[0].second}); // name used twice
    EXPECT_THROW(seep::writeVtp(path("bad.vtp"), d), std::invalid_argument);
    d = s.data();
    d.points = {}; // points without positions
    EXPECT_THROW(seep::writeVtp(path("bad.vtp"), d), std::invalid_argument);
    EXPECT_FALSE(fs::exists(path("bad.vtp")));
}

TEST_F(FieldFileTest, VtkSeriesWritesCollection)
{
    const fs::path vtkDir = path("case/VTK"); // created by VtkSeries
    seep::VtkSeries series(vtkDir, "particles");
    EXPECT_TRUE(fs::is_directory(vtkDir));
    EXPECT_EQ(series.pvdFile(), vtkDir / "particles.pvd");
    const double times[] = {0.0, 0.5, 0.1 + 0.2 + 0.7};
    for (int i = 0; i < 3; ++i) series.add(times[i], Sample(4 + i, i).data());

    EXPECT_EQ(listing(vtkDir), (std::vector<std::string>{"particles.pvd", "particles_000000.vtp",
                                                         "particles_000001.vtp", "particles_000002.vtp"}));
    const std::string text = readText(series.pvdFile());
    EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0), 0u) << text;
    EXPECT_NE(text.find("<DataSet timestep=\"0.5\" group=\"\" part=\"0\" "
                        "file=\"particles_000001.vtp\"/>"),
              std::string::npos)
        << text;

    const auto entries = parsePvd(series.pvdFile());
    ASSERT_EQ(entries.size(), 3u);
    for (int i = 0; i < 3; ++i)
    {
        EXPECT_EQ(entries[i].first, times[i]); // exact: written with round-trip precision
        auto poly = readVtp(vtkDir / entries[i].second);
        ASSERT_TRUE(poly);
        EXPECT_EQ(poly->GetNumberOfPoints(), 4 + i);
    }

#ifdef SEEP_HAVE_COLLECTION_READER
    auto reader = vtkSmartPointer<vtkXMLCollectionReader>::New();
    reader->SetFileName(series.pvdFile().c_str());
    reader->UpdateInformation();
    EXPECT_EQ(reader->GetNumberOfTimeSteps(), 3);
#endif
}

TEST_F(FieldFileTest, VtkSeriesRestartKeepsEarlierEntries)
{
    const fs::path vtkDir = path("VTK");
    {
        seep::VtkSeries series(vtkDir, "p");
        for (double t : {0.0, 0.5, 1.0, 1.5}) series.add(t, Sample(2).data());
    }
    {
        // Restart from t = 1 (with a little round-off): 0, 0.5 and 1 stay, 1.5 goes at once.
        seep::VtkSeries series(vtkDir, "p", 1.0 - 1e-14);
        auto entries = parsePvd(series.pvdFile());
        ASSERT_EQ(entries.size(), 3u);
        EXPECT_EQ(entries[2].first, 1.0);
        EXPECT_EQ(entries[2].second, "p_000002.vtp");

        series.add(1.25, Sample(3).data());
        entries = parsePvd(series.pvdFile());
        ASSERT_EQ(entries.size(), 4u);
        EXPECT_EQ(entries[3].first, 1.25);
        EXPECT_EQ(entries[3].second, "p_000003.vtp"); // numbering continues after the kept ones
        EXPECT_EQ(readVtp(vtkDir / "p_000003.vtp")->GetNumberOfPoints(), 3);

        // The same time again replaces the entry, keeping the series increasing.
        series.add(1.25, Sample(5).data());
        entries = parsePvd(series.pvdFile());
        ASSERT_EQ(entries.size(), 4u);
        EXPECT_EQ(entries[3].second, "p_000004.vtp");
    }
    {
        // Restart from 0: only the entry at t = 0 stays.
        seep::VtkSeries series(vtkDir, "p", 0.0);
        series.add(0.25, Sample(1).data());
        const auto entries = parsePvd(series.pvdFile());
        ASSERT_EQ(entries.size(), 2u);
        EXPECT_EQ(entries[0].second, "p_000000.vtp");
        EXPECT_EQ(entries[1].second, "p_000001.vtp");
    }
    {
        // A fresh series (keepUpTo < 0) ignores the old collection.
        seep::VtkSeries series(vtkDir, "p");
        series.add(2.0, Sample(1).data());
        const auto entries = parsePvd(series.pvdFile());
        ASSERT_EQ(entries.size(), 1u);
        EXPECT_EQ(entries[0].second, "p_000000.vtp");
    }
    {
        // Restart without a .pvd present: starts at index 0.
        seep::VtkSeries series(path("other"), "q", 3.0);
        series.add(3.5, Sample(1).data());
        const auto entries = parsePvd(series.pvdFile());
        ASSERT_EQ(entries.size(), 1u);
        EXPECT_EQ(entries[0].second, "q_000000.vtp");
    }
    for (const auto& name : listing(vtkDir)) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
}

TEST_F(FieldFileTest, VtkSeriesRejectsBrokenCollection)
{
    writeText("VTK/p.pvd", "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\">\n<Collection>\n"
                           "<DataSet timestep=\"abc\" file=\"p_000000.vtp\"/>\n</Collection>\n</VTKFile>\n");
    try
    {
        seep::VtkSeries series(path("VTK"), "p", 1.0);
        FAIL() << "no exception";
    }
    catch (const seep::InputError& e)
    {
        EXPECT_EQ(e.file(), path("VTK/p.pvd").string());
        EXPECT_EQ(e.line(), 4);
    }
}

/*---------------------------------------------------------------------------*\
Description
    head.vtu: seepPotentialFoam's finite element solution (FiniteElementSeepage.H) as a VTK
    unstructured grid of triangles, for ParaView and for the SPH run that compares itself with it
    (referenceError) or starts from it (a fluid block's `surface seepPotentialFoam`). Written and
    read with src/io/VtkXml.H, without the VTK library.
      point data  h (total head), pressureHead, p (rho0 g max(0, pressureHead)), streamFunction
                  (its contours with those of h are the flow net), condition (NodeCondition)
      cell data   U (Darcy velocity of the saturated part), zone, saturated (wet area fraction)
      field data  surfaceX, surfaceY (the free surface, p = 0: pieces separated by NaN),
                  exitPoint (x y where the phreatic line leaves the soil: exitPointOf; NaN if none)
    Case coordinates throughout.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SeepageMesh.H"
#include "SteadyDomain.H"

#include <array>
#include <filesystem>
#include <vector>

namespace seep {

struct FiniteElementSolution;

// Where the phreatic line leaves the soil: the end of the free surface's longest piece that lies
// on a seepage face (within two element sizes of a node held at h = y there, the nearer end);
// false when no piece ends on one (no seepage face).
bool exitPointOf(const FiniteElementSolution& s, Point2& exit);

void writeMeshSolutionFile(const std::filesystem::path& file, const FiniteElementSolution& s, double rho0, double g);

// What a run reads back: the mesh, the fields and interpolation in it.
class MeshSolution
{
public:
    std::vector<Point2> nodes;
    std::vector<std::array<int, 3>> triangles;
    std::vector<double> head, pressureHead; // per node
    std::vector<Point2> velocity;           // per triangle
    std::vector<std::vector<Point2>> surface;
    Point2 exitPoint{0.0, 0.0};
    bool hasExitPoint = false;
    Point2 lower{0.0, 0.0}, upper{0.0, 0.0}; // the mesh's bounding box

    // Whether p lies in the meshed soil.
    bool covers(const Point2& p) const;
    // Linear in the triangle; NaN outside the mesh.
    double pressureHeadAt(const Point2& p) const;
    // The Darcy velocity of the triangle holding p where p is wet, else 0; 0 outside.
    Point2 velocityAt(const Point2& p) const;
    // The highest point of the free surface above x (NaN where no piece of it crosses x).
    double surfaceAt(double x) const;

    void index(); // builds the locator (readMeshSolutionFile calls it)

private:
    TriangleLocator locator_;
    int locate(const Point2& p, std::array<double, 3>& w) const;
};

// Throws std::runtime_error naming the file when it is missing, damaged or lacks an array.
MeshSolution readMeshSolutionFile(const std::filesystem::path& file);

} // namespace seep

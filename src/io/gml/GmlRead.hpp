#pragma once
// Private to io/gml: the SBRT-GML reader. The document is read once, streaming; partitions may
// come in any order, so their intervals are collected in document order and put in cell order
// at the end (GmlAssemble.cpp), when the sbrt:StackModel (which follows the partitions) is
// known. See schema/README.md for the layout and the checks.

#include "io/common/XmlIn.hpp"
#include "io/gml/GmlCrs.hpp"
#include "io/gml/GmlWrite.hpp"
#include "strata/io/gml/StackGml.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace strata::io::gml {

// The hardened XML input, shared with the BRO XML borehole reader (io/common).
using xml::resolveLocation;
using xml::XmlIn;
using xml::XmlLocation;
using xml::XmlNode;
using xml::XmlSource;

/// The axes of the coverage, from the root cis:Envelope.
struct AxisLayout {
    std::string srsName;               ///< srsName of the root envelope
    std::array<std::string, 3> labels; ///< axis labels in CRS order
    std::array<AxisRole, 3> roles;     ///< model coordinate of each axis
    double baseM = 0.0;                ///< lower bound of the vertical axis, metres
};

/// One partition: its cells and where its intervals sit in the collected arrays.
struct PartitionRecord {
    CellBlock block;                 ///< cells, from cis:GridLimits
    std::uint64_t firstStack = 0;    ///< index of its first stack in ReadDoc::stackSizes
    std::uint64_t firstInterval = 0; ///< index of its first interval
    long line = 0;                   ///< line of its cis:Partition start tag
    std::array<double, 2> centre{};  ///< first grid point along x and y (cis:RegularAxis)
    std::array<double, 2> step{};    ///< resolution along x and y
};

/// One sbrt:Material entry.
struct MaterialEntry {
    std::uint64_t id = 0; ///< id intervals use
    Material material;    ///< name, code, colour
    XmlLocation where;    ///< for duplicate-id errors
};

/// One sbrt:IntervalProperty.
struct PropertyEntry {
    std::string name;  ///< property name
    std::string field; ///< swe:field / tuple field name
    std::string unit;  ///< UCUM unit, may be empty
};

/// The parsed sbrt:StackModel.
struct ModelInfo {
    Grid2D grid;                                                ///< the horizontal grid
    double zBase = 0.0;                                         ///< base height, metres
    std::uint64_t intervals = 0;                                ///< declared interval total
    bool hasCellFlags = false;                                  ///< the model has a flag per cell
    std::vector<MaterialEntry> materials;                       ///< material table entries
    std::vector<PropertyEntry> properties;                      ///< properties in tuple order
    std::vector<std::pair<std::uint64_t, std::uint64_t>> flags; ///< (cell, flags) pairs
    std::optional<VoxelSource> voxelSource;                     ///< source voxel grid
    XmlLocation where;                                          ///< the sbrt:StackModel element
};

/// Everything collected while reading.
struct ReadDoc {
    std::optional<AxisLayout> axes;             ///< from the root envelope
    std::vector<PartitionRecord> partitions;    ///< in document order
    std::vector<std::uint32_t> stackSizes;      ///< per partition cell, row-major per block
    std::vector<MaterialId> material;           ///< per interval, document order
    std::vector<float> tops;                    ///< metres above z_base, document order
    std::vector<std::vector<float>> properties; ///< per property, per interval
    std::optional<std::vector<std::string>> propertyFields; ///< from the first partition
    XmlLocation fieldsWhere;                                ///< where propertyFields came from
    std::optional<double> tileBase;                 ///< sbrt:StackAxis base of compact tiles
    XmlLocation tileBaseWhere;                      ///< where it came from
    bool anyAbsolute = false;                       ///< a standard partition was read
    std::vector<std::string> rangeFields;           ///< swe:field names of the root range type
    XmlLocation rangeWhere;                         ///< the root swe:DataRecord
    std::optional<ModelInfo> model;                 ///< the sbrt:StackModel
    std::optional<std::uint64_t> emptyDomainValues; ///< value count of a model without intervals
    std::optional<XmlLocation> nonZeroValue;        ///< first value of it that is not 0
    std::vector<XmlLocation> firstUse;              ///< first interval using each material id
    std::vector<bool> used;                         ///< material ids seen
    ProgressFn progress;                            ///< reader progress callback
    XmlLocation rootWhere;                          ///< the root element
    /// Note that an interval uses a material id (keeps the first location for errors).
    void noteMaterial(MaterialId id, const XmlIn& in, long offset);
};

/// Root element kinds the reader knows.
enum class RootKind { Compact, Standard, Thesis, Unknown };
/// Kind of the current start tag as a root element.
RootKind rootKind(const XmlIn& in);

/// Read the children of the root coverage (the cursor is on its start tag).
void readCoverage(XmlIn& in, ReadDoc& doc);
/// Read a cis:PartitionSet (cursor on its start tag).
void readPartitionSet(XmlIn& in, ReadDoc& doc);
/// Read an sbrt:StackModel (cursor on its start tag).
void readStackModel(XmlIn& in, ReadDoc& doc);
/// Read the root cis:RangeType (cursor on its start tag).
void readRangeType(XmlIn& in, ReadDoc& doc);
/// Check everything collected and build the grid.
StackGrid assembleGrid(const XmlIn& in, ReadDoc& doc, const GmlReadOptions& options);
/// Read a thesis figure 4.7 style document (cursor on its root start tag).
StackGrid readThesisDocument(XmlIn& in, const GmlReadOptions& options);
/// Read any supported document from a source (file or memory).
StackGrid readGmlSource(const XmlSource& source, const GmlReadOptions& options);

/// A required attribute as a double.
double doubleAttr(const XmlIn& in, const char* name);
/// A required attribute as a non-negative integer.
std::uint64_t integerAttr(const XmlIn& in, const char* name);
/// Split an attribute value at white space.
std::vector<std::string> splitList(const std::string& text);
/// Move to the next start tag among the children of the current element; false at its end.
bool nextChild(XmlIn& in);

} // namespace strata::io::gml

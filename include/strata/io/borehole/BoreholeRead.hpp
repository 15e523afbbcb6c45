#pragma once
/// @file BoreholeRead.hpp
/// @brief Borehole logs from CSV tables, AGS 4.0 / 3.1 files and BRO XML (the Dutch key
/// register's BHR-GT, BHR-G and BHR-P boreholes) into a field::BoreholeSet (thesis 3.3: each
/// vertical hole is a stack of units at one (x, y)).
///
/// What every reader guarantees for the set it returns:
/// - holes in file order; each hole's intervals sorted top to bottom, depths in metres below
///   the collar (feet are converted), collar elevations in metres;
/// - zero-thickness intervals are kept (a real log may record a unit as present but too thin
///   to measure; the layer-cake builder drops them);
/// - gaps between intervals stay gaps (the builder makes them unknown); an empty unit code
///   means an interval of unknown material;
/// - depths within options.depthToleranceM of the base above are snapped to it; duplicates
///   are dropped, an interval overlapping the one above starts at its base (dropped if
///   nothing is left), gaps are noted; each repair is a field::ReadNote naming hole, file
///   and line, and a ParseError with the same message under options.strict;
/// - two holes at the same position are not an error here (the builder has a rule for them);
/// - a CSV hole whose x and y are both empty is left out with a MissingPosition note, one with
///   an empty ground level with a MissingGroundLevel note (unless keepMissingGroundLevel);
/// - `units` maps every non-empty unit code used by an interval to Material{name, code}.
/// Inclined holes (CSV inclination / dip and azimuth, AGS HOLE_INCL / HOLE_ORNT or HORN) are
/// desurveyed (see field::Borehole); impossible or filler angles are taken as vertical
/// with a BadOrientation note. Errors are ParseError "<file>:<line>:
/// <problem>" for bad content, IoError for unreadable files, ValueError for values outside
/// their domain (e.g. latitude 91 degrees).

#include "strata/field/BoreholeLog.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

/// File formats holding borehole logs.
enum class BoreholeFormat {
    Csv,  ///< collars and intervals as CSV (one file with all columns, or two files)
    Ags4, ///< AGS 4.x: quoted CSV with "GROUP" / "HEADING" / "UNIT" / "TYPE" / "DATA" rows
    Ags3, ///< AGS 3.x: quoted CSV with "**GROUP" / "*HEADING" / "<UNITS>" / "<CONT>" lines
    /// BRO XML (GML 3.2 inside): BHR-GT, BHR-G or BHR-P objects in a dispatchDataResponse or a
    /// registrationRequest. Position from the deliveredLocation in RD New (EPSG:28992) when
    /// every hole has one, else the standardizedLocation in ETRS89 (EPSG:4258, x = longitude,
    /// y = latitude, degrees, no datum shift, with an AssumedSrs note); collar elevation from
    /// the deliveredVerticalPosition offset (metres, NAP; another or no datum is noted);
    /// layers from upperBoundary / lowerBoundary (metres below the surface) of the first
    /// descriptive log; unit = geotechnicalSoilName (BHR-GT), soilNameNEN5104 (BHR-G) or
    /// standardSoilName (BHR-P), empty (unknown) without one; unit names are the codes'
    /// words ("zwakZandigSilt" is named "zwak zandig silt"). Read with DTDs, entities and
    /// the network off; a DOCTYPE is a ParseError.
    BroXml,
};

/// Unit of a length column.
enum class LengthUnit {
    Metre, ///< metres
    Foot,  ///< international feet (0.3048 m)
};

/// Which AGS GEOL column names the unit of an interval.
enum class AgsUnitSource {
    StratigraphyThenLegend, ///< GEOL_GEOL when filled on that row, else GEOL_LEG (default)
    Stratigraphy,           ///< GEOL_GEOL only (rows without it are unknown)
    Legend,                 ///< GEOL_LEG only (rows without it are unknown)
};

/// CSV column names; an empty field means "try the defaults listed". Names match ignoring
/// case and surrounding blanks, with inner blanks and '-' read as '_' ("Hole ID" = hole_id).
/// A name given here must exist in the header. On the command line each is
/// `--columns KEY=NAME` with KEY the member name (id, x, ..., unitName). A default never takes
/// a column another role already took. CSV files are read by strata/util/CsvReader.hpp
/// (RFC 4180 quotes, CRLF, BOM, ',' ';' or tab, decimal commas with ';').
struct BoreholeCsvColumns {
    /// Hole id; defaults id, hole_id, holeid, loca_id, borehole, borehole_id, bh_id, hole, nr,
    /// then name (only in a table with a unit column, or a collars-only table).
    std::string id;
    /// Collar x (SRS units); defaults x, easting, east, easting_m, loca_nate, hole_nate.
    std::string x;
    /// Collar y (SRS units); defaults y, northing, north, northing_m, loca_natn, hole_natn.
    std::string y;
    /// Collar elevation (ground level); defaults z, elevation, elev, elevation_m,
    /// ground_level, ground_level_m, surface, altitude, maaiveld, collar_z, gl, rl, loca_gl,
    /// hole_gl. An empty value: see BoreholeReadOptions::keepMissingGroundLevel.
    std::string z;
    /// Collar latitude, degrees (used when there is no x/y column); defaults lat, latitude.
    std::string lat;
    /// Collar longitude, degrees; defaults lon, long, longitude, lng.
    std::string lon;
    /// Per-row SRS identifier; defaults srs, crs, epsg.
    std::string srs;
    /// Interval top depth below the collar; defaults from, top, top_depth, top_depth_m,
    /// depth_from, from_m, geol_top.
    std::string from;
    /// Interval base depth below the collar; defaults to, bottom, base, base_depth,
    /// base_depth_m, depth_to, to_m, geol_base (so top+bottom and top+base are pairs).
    std::string to;
    /// Unit code. Defaults, best first (header order on a tie): stratigraphic strat*,
    /// formation*, unit, unit_code; geological geol*; lithological lith*, legend_code; then
    /// code (names ending _name, _desc, _top, _base, _depth, _colour... are never codes).
    /// With several candidates the best is taken and a ReadNoteKind::ColumnChoice note says
    /// which.
    std::string unit;
    /// Unit name; defaults legend_name, unit_name, lithology_name, geology_name, name.
    std::string unitName;
    /// Hole inclination, degrees: 0 and +-90 are vertical, a positive value in (0, 90) is
    /// measured from vertical, a negative one in (-90, 0) below horizontal (the mining
    /// convention); defaults inclination, incl, inc.
    std::string inclination;
    /// Hole dip, degrees from horizontal (+-90 = vertical); defaults dip.
    std::string dip;
    /// Hole azimuth, degrees clockwise from grid north (for inclined holes); defaults
    /// azimuth, azi, bearing.
    std::string azimuth;
};

/// Options of the borehole readers.
struct BoreholeReadOptions {
    std::optional<BoreholeFormat> format; ///< force a format; default: detectBoreholeFormat()
    /// SRS of the collar x, y. Empty: the CSV srs column; else "OGC:CRS84" for lat/lon
    /// collars (x = longitude, y = latitude), "EPSG:27700" (British National Grid) for AGS,
    /// empty for CSV x/y, RD New else ETRS89 for BRO XML. A CSV srs column that disagrees with
    /// a given SRS is an error; for BRO XML it picks the location in that SRS (every hole
    /// must have one).
    std::string srs;
    LengthUnit depthUnit = LengthUnit::Metre;     ///< unit of CSV from/to depths
    LengthUnit elevationUnit = LengthUnit::Metre; ///< unit of CSV collar elevations
    BoreholeCsvColumns columns;                   ///< CSV column names
    char delimiter = '\0'; ///< CSV field separator; '\0' = detect from the header (, ; tab)
    AgsUnitSource agsUnit = AgsUnitSource::StratigraphyThenLegend; ///< AGS unit column
    /// A hole counts as vertical if its inclination / dip is within this many degrees of
    /// vertical (degrees, >= 0).
    double verticalToleranceDeg = 1.0;
    /// Unit legend CSVs (see readUnitLegendCsv); names found there replace the file's names,
    /// the first table naming a code wins.
    std::vector<std::filesystem::path> legendCsvs;
    /// Depth differences up to this are rounding noise and are snapped (metres, >= 0).
    double depthToleranceM = 0.001;
    /// Every repair (field::isRepair) is a ParseError instead of a note.
    bool strict = false;
    /// Keep holes without ground level, with collarZ = NaN, for the caller to fill (e.g. from
    /// a DEM); by default they are left out with a MissingGroundLevel note.
    bool keepMissingGroundLevel = false;
};

/// The format of a borehole file: BroXml if its first non-blank character (after a UTF-8 BOM)
/// is '<', Ags4 if a row starts with the field "GROUP", Ags3 if a line starts with a "**NAME"
/// field, Csv otherwise (reads at most the first 64 KiB).
/// Throws IoError if the file cannot be read.
BoreholeFormat detectBoreholeFormat(const std::filesystem::path& path);

/// Read one borehole file: a BRO XML file (all its boreholes), an AGS 4 / AGS 3 file, or a
/// CSV file with both collar and interval columns (collar values repeated on every row of a hole, rows without from/to
/// only place the collar).
field::BoreholeSet readBoreholes(const std::filesystem::path& path,
                                 const BoreholeReadOptions& options = {});

/// Read a collars CSV (id, x, y, z or lat, lon, elevation) and an intervals CSV (id, from,
/// to, unit[, name]). A collar without intervals is kept with an empty log; an interval
/// whose hole has no collar is a ParseError.
field::BoreholeSet readBoreholes(const std::filesystem::path& collarsPath,
                                 const std::filesystem::path& intervalsPath,
                                 const BoreholeReadOptions& options = {});

/// Borehole files in a directory: its regular files ending in .csv, .ags, .txt or .xml (any
/// case), not recursing, sorted by name. Throws IoError if it cannot be listed or holds none.
std::vector<std::filesystem::path> boreholeFilesIn(const std::filesystem::path& directory);

/// The set with every collar and desurveyed interval position converted to `srs` (heights
/// unchanged; x, y are easting, northing or longitude, latitude whatever the CRS's axis
/// order). UnsupportedError if either SRS cannot be converted (see srs::Transform).
field::BoreholeSet reprojectBoreholes(field::BoreholeSet set, const std::string& srs);

/// Read several borehole files (each as readBoreholes(path) does; a directory stands for
/// boreholeFilesIn(it)) into one set: holes in the order read, units and notes of all files.
/// The set is in the SRS of the first file that gives one (compared as identifiers, so
/// EPSG:28992 equals its OGC URI; a file that gives none takes it); a file in another SRS is
/// converted to it with a Reprojected note, or, if it cannot be, is a ParseError naming both
/// files. The
/// same hole id in two files is a ParseError naming both, unless the two logs are identical
/// (then the second is dropped with a Duplicate note).
field::BoreholeSet readBoreholeFiles(const std::vector<std::filesystem::path>& paths,
                                     const BoreholeReadOptions& options = {});

} // namespace strata::io

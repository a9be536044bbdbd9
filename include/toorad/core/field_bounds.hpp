#pragma once
/// @file
/// The bounds a file may give a numeric field. Structs that are read from and written to files list
/// their fields once, in a `visit_fields(object, visitor)` function that calls
/// `visitor(key, field, bounds)` for each field in file order; the reader, the writer and the
/// reader's list of allowed keys all walk that one list (after Drake's `Serialize(Archive*)`).

namespace toorad {

/// A closed range [lo, hi], or (lo, hi] when `lo_open`, for a field read from a file. These bounds
/// reject absurd values at the file boundary; the models' own constructors check the cross-field
/// rules (a radius larger than its segment, …).
struct FieldBounds {
  double lo;
  double hi;
  bool lo_open = false;
};

}  // namespace toorad

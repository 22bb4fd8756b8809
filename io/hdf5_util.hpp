#pragma once
// Small helpers over the HDF5 C API: attributes, whole datasets, 1D datasets that grow
// by appending (chunked, unlimited), and reading them back.
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "errors.hpp"

namespace wisp::h5 {

// A failed HDF5 call (disk full, file gone) ends the run; the frames already flushed stay.
inline void check(herr_t status, const char* what) {
    if (status < 0) throw RunFailure(std::string("HDF5 error while ") + what + " (disk full or file removed?)");
}

template <class T> hid_t type_of();
template <> inline hid_t type_of<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t type_of<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t type_of<int>() { return H5T_NATIVE_INT; }
template <> inline hid_t type_of<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> inline hid_t type_of<std::uint32_t>() { return H5T_NATIVE_UINT32; }

template <class T>
void attr(hid_t obj, const char* name, T value) {
    if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name, type_of<T>(), space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type_of<T>(), &value);
    H5Aclose(a);
    H5Sclose(space);
}

inline void attr(hid_t obj, const char* name, const std::string& value) {
    if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.empty() ? 1 : value.size());
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, value.empty() ? "" : value.c_str());
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
}

// A 1D dataset of n elements, written a piece at a time so that a frame of a large run
// holds no copy of a whole field beside the particles: fill(first, count, out) puts
// elements first .. first + count - 1 into out, and is called for consecutive pieces in
// order.
template <class T, class Fill>
void dataset(hid_t group, const char* name, hsize_t n, Fill&& fill) {
    constexpr hsize_t piece = hsize_t{1} << 16;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(group, name, type_of<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0) throw RunFailure(std::string("HDF5 error while creating dataset ") + name);
    std::vector<T> values(std::min(n, piece));
    for (hsize_t first = 0; first < n; first += piece) {
        const hsize_t count = std::min(piece, n - first);
        fill(first, count, values.data());
        const hid_t mem = H5Screate_simple(1, &count, nullptr);
        H5Sselect_hyperslab(space, H5S_SELECT_SET, &first, nullptr, &count, nullptr);
        const herr_t status = H5Dwrite(d, type_of<T>(), mem, space, H5P_DEFAULT, values.data());
        H5Sclose(mem);
        check(status, "writing a frame");
    }
    H5Dclose(d);
    H5Sclose(space);
}

template <class T>
void create_growing(hid_t group, const char* name) {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 4096;
    const hid_t space = H5Screate_simple(1, &zero, &unlimited);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 1, &chunk);
    const hid_t d = H5Dcreate2(group, name, type_of<T>(), space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Dclose(d);
    H5Pclose(props);
    H5Sclose(space);
}

template <class T>
void append(hid_t group, const char* name, const std::vector<T>& rows) {
    if (rows.empty()) return;
    const hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
    hid_t space = H5Dget_space(d);
    hsize_t old_size = 0;
    H5Sget_simple_extent_dims(space, &old_size, nullptr);
    H5Sclose(space);
    const hsize_t count = rows.size(), new_size = old_size + count;
    check(H5Dset_extent(d, &new_size), "extending a series");
    space = H5Dget_space(d);
    H5Sselect_hyperslab(space, H5S_SELECT_SET, &old_size, nullptr, &count, nullptr);
    const hid_t mem = H5Screate_simple(1, &count, nullptr);
    check(H5Dwrite(d, type_of<T>(), mem, space, H5P_DEFAULT, rows.data()), "appending to a series");
    H5Sclose(mem);
    H5Sclose(space);
    H5Dclose(d);
}

// An (n, 2) virtual dataset whose columns are two 1D datasets of the same file: the
// XY geometry that XDMF readers want, without storing the positions twice.
inline void joined_columns(hid_t group, const char* name, const std::string& first, const std::string& second,
                           hsize_t n) {
    const hsize_t dims[2] = {n, 2};
    const hid_t joined = H5Screate_simple(2, dims, nullptr);
    const hid_t column = H5Screate_simple(1, &n, nullptr);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    const std::string* sources[2] = {&first, &second};
    for (hsize_t c = 0; c < 2; ++c) {
        const hsize_t start[2] = {0, c}, count[2] = {n, 1};
        const hid_t target = H5Scopy(joined);
        H5Sselect_hyperslab(target, H5S_SELECT_SET, start, nullptr, count, nullptr);
        check(H5Pset_virtual(props, target, ".", sources[c]->c_str(), column), "mapping a joined dataset");
        H5Sclose(target);
    }
    const hid_t d = H5Dcreate2(group, name, H5T_NATIVE_DOUBLE, joined, H5P_DEFAULT, props, H5P_DEFAULT);
    if (d < 0) throw RunFailure(std::string("HDF5 error while creating dataset ") + name);
    H5Dclose(d);
    H5Pclose(props);
    H5Sclose(column);
    H5Sclose(joined);
}

// Reading. A missing attribute reads as empty or 0; callers that need it check has_attr.
inline bool has_attr(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

inline std::string string_attr(hid_t obj, const char* name) {
    if (!has_attr(obj, name)) return "";
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    std::string out(H5Tget_size(type), '\0');
    H5Aread(a, type, out.data());
    H5Tclose(type);
    H5Aclose(a);
    while (!out.empty() && out.back() == '\0') out.pop_back();
    return out;
}

inline double number_attr(hid_t obj, const char* name) {
    double v = 0.0;
    if (!has_attr(obj, name)) return v;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    return v;
}

inline std::int64_t integer_attr(hid_t obj, const char* name) {
    std::int64_t v = 0;
    if (!has_attr(obj, name)) return v;
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
    return v;
}

inline bool exists(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }

inline hsize_t dataset_length(hid_t loc, const char* name) {
    if (!exists(loc, name)) return 0;
    const hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    H5Sclose(space);
    H5Dclose(d);
    return n;
}

// A whole 1D dataset; throws InputError (naming `what`) if it cannot be read.
template <class T>
std::vector<T> read(hid_t loc, const char* name, const std::string& what) {
    std::vector<T> out(dataset_length(loc, name));
    const hid_t d = exists(loc, name) ? H5Dopen2(loc, name, H5P_DEFAULT) : -1;
    const bool ok = d >= 0 && (out.empty() || H5Dread(d, type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0);
    if (d >= 0) H5Dclose(d);
    if (!ok) throw InputError(what + ": cannot read " + name);
    return out;
}

// Shortens a growing dataset to its first n rows.
inline void truncate(hid_t loc, const char* name, hsize_t n) {
    const hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
    check(d >= 0 ? H5Dset_extent(d, &n) : -1, "shortening a series");
    H5Dclose(d);
}

// The names of a group's links, in name order.
inline std::vector<std::string> children(hid_t group) {
    std::vector<std::string> names;
    H5G_info_t info;
    H5Gget_info(group, &info);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
        const ssize_t len = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
        std::string name(static_cast<std::size_t>(len), '\0');
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), len + 1, H5P_DEFAULT);
        names.push_back(name);
    }
    return names;
}

}  // namespace wisp::h5

#include "results/Hdf5File.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>
#include <hdf5.h>

namespace gc {

namespace {

// Closes an HDF5 handle when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
        if (id_ < 0) throw Failure("HDF5: cannot open or create " + what);
    }
    ~Handle() { close_(id_); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    operator hid_t() const { return id_; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
    if (status < 0) throw Failure("HDF5: " + what + " failed");
}

std::string parentOf(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Hdf5File::Hdf5File(const std::filesystem::path& path, Mode mode) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr noise
    id_ = mode == Mode::Create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                               : H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) throw Failure(fmt::format("HDF5: cannot open {}", path.string()));
}

Hdf5File::~Hdf5File() { H5Fclose(static_cast<hid_t>(id_)); }

void Hdf5File::ensureGroup(const std::string& path) {
    if (path == "/" || H5Lexists(static_cast<hid_t>(id_), path.c_str(), H5P_DEFAULT) > 0) return;
    ensureGroup(parentOf(path));
    Handle g(H5Gcreate2(static_cast<hid_t>(id_), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Gclose, path);
}

void Hdf5File::writeVector(const std::string& path, const std::vector<double>& values) {
    writeArray(path, values, {values.size()});
}

void Hdf5File::writeMatrix(const std::string& path, const std::vector<std::vector<double>>& rows) {
    std::vector<double> flat;
    for (const auto& r : rows) {
        if (r.size() != rows[0].size()) throw std::logic_error("writeMatrix: ragged rows");
        flat.insert(flat.end(), r.begin(), r.end());
    }
    writeArray(path, flat, {rows.size(), rows.empty() ? 0 : rows[0].size()});
}

void Hdf5File::writeArray(const std::string& path, const std::vector<double>& flat,
                          const std::vector<unsigned long long>& dims) {
    ensureGroup(parentOf(path));
    const std::vector<hsize_t> extent(dims.begin(), dims.end());
    Handle space(H5Screate_simple(static_cast<int>(extent.size()), extent.data(), nullptr), H5Sclose,
                 path);
    Handle set(H5Dcreate2(static_cast<hid_t>(id_), path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT,
                          H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose, path);
    if (!flat.empty()) check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()), path);
}

void Hdf5File::writeAttribute(const std::string& object, const std::string& name,
                              const std::string& value) {
    ensureGroup(object);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, name);
    check(H5Tset_size(type, value.size() + 1), name);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
    Handle attr(H5Acreate_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), type, space,
                                  H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, object + "@" + name);
    check(H5Awrite(attr, type, value.c_str()), name);
}

void Hdf5File::writeAttribute(const std::string& object, const std::string& name, double value) {
    ensureGroup(object);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
    Handle attr(H5Acreate_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(),
                                  H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, object + "@" + name);
    check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), name);
}

std::vector<double> Hdf5File::readVector(const std::string& path) const {
    Handle set(H5Dopen2(static_cast<hid_t>(id_), path.c_str(), H5P_DEFAULT), H5Dclose, path);
    Handle space(H5Dget_space(set), H5Sclose, path);
    std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    if (!values.empty()) check(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path);
    return values;
}

std::string Hdf5File::readStringAttribute(const std::string& object, const std::string& name) const {
    Handle attr(H5Aopen_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), H5P_DEFAULT,
                                H5P_DEFAULT),
                H5Aclose, object + "@" + name);
    Handle type(H5Aget_type(attr), H5Tclose, name);
    std::string value(H5Tget_size(type), '\0');
    check(H5Aread(attr, type, value.data()), name);
    return value.c_str();
}

double Hdf5File::readNumberAttribute(const std::string& object, const std::string& name) const {
    Handle attr(H5Aopen_by_name(static_cast<hid_t>(id_), object.c_str(), name.c_str(), H5P_DEFAULT,
                                H5P_DEFAULT),
                H5Aclose, object + "@" + name);
    double value = 0;
    check(H5Aread(attr, H5T_NATIVE_DOUBLE, &value), name);
    return value;
}

}  // namespace gc

// A small RAII layer over the HDF5 C API: groups, 1-D and 2-D double
// datasets, string and number attributes. Only what extraction needs.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace gc {

class Hdf5File {
public:
    enum class Mode { Create, Read };
    Hdf5File(const std::filesystem::path& path, Mode mode);
    ~Hdf5File();
    Hdf5File(const Hdf5File&) = delete;
    Hdf5File& operator=(const Hdf5File&) = delete;

    // Paths are absolute inside the file ("/diagnostics/time"); missing
    // parent groups are created.
    void writeVector(const std::string& path, const std::vector<double>& values);
    void writeMatrix(const std::string& path, const std::vector<std::vector<double>>& rows);
    void writeAttribute(const std::string& object, const std::string& name, const std::string& value);
    void writeAttribute(const std::string& object, const std::string& name, double value);

    std::vector<double> readVector(const std::string& path) const;
    std::string readStringAttribute(const std::string& object, const std::string& name) const;
    double readNumberAttribute(const std::string& object, const std::string& name) const;

private:
    void ensureGroup(const std::string& path);
    void writeArray(const std::string& path, const std::vector<double>& flat,
                    const std::vector<unsigned long long>& dims);
    long long id_;
    std::filesystem::path path_;
};

}  // namespace gc

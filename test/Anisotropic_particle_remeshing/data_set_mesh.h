// A mesh of CGAL's data set for the tests that remesh real inputs: Debian's libcgal-demo
// installs it as /usr/share/doc/libcgal-dev/data.tar.gz, APR_CGAL_DATA names another copy.
#ifndef APR_TEST_DATA_SET_MESH_H
#define APR_TEST_DATA_SET_MESH_H

#include <cstdlib>
#include <fstream>
#include <string>

// Extracts data/meshes/NAME of the data set into the folder `dir` and returns the file's
// path; "" when the data set is missing (the test is skipped: `missing` says why), and
// `failed` the command that did not work when the extraction fails.
inline std::string extract_data_set_mesh(const std::string& name, const std::string& dir,
                                         std::string& missing, std::string& failed)
{
  const char* env = std::getenv("APR_CGAL_DATA");
  const std::string tarball = env != nullptr ? env : "/usr/share/doc/libcgal-dev/data.tar.gz";
  if(!std::ifstream(tarball).good())
  {
    missing = "CGAL's data set " + tarball + " is missing";
    return "";
  }
  const std::string cmd = "mkdir -p '" + dir + "' && tar xzf '" + tarball + "' -C '" + dir
                          + "' --strip-components=2 data/meshes/" + name;
  if(std::system(cmd.c_str()) != 0)
  {
    failed = cmd;
    return "";
  }
  return dir + "/" + name;
}

// In a test body: `path` = the extracted mesh, or the test is skipped (data set missing)
// or fails (extraction).
#define APR_EXTRACT_DATA_SET_MESH(path, name, dir)                                       \
  std::string path;                                                                     \
  {                                                                                     \
    std::string missing_, failed_;                                                      \
    path = extract_data_set_mesh(name, dir, missing_, failed_);                         \
    if(!missing_.empty()) GTEST_SKIP() << missing_;                                     \
    ASSERT_TRUE(failed_.empty()) << failed_;                                            \
  }

#endif // APR_TEST_DATA_SET_MESH_H

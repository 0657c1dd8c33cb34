// bus/bus_key: what a key file must be, and the messages when it is not.
#include "bus_key.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace aloft::bus {
namespace {

namespace fs = std::filesystem;

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/aloft-bus-key-test.XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file of `size` bytes 0, 1, 2, ... with `mode`.
  std::string write(const std::string& name, std::size_t size, mode_t mode) {
    const std::string path = dir_ + "/" + name;
    std::ofstream out(path, std::ios::binary);
    for (std::size_t i = 0; i < size; ++i) out.put(static_cast<char>(i));
    out.close();
    EXPECT_EQ(chmod(path.c_str(), mode), 0);
    return path;
  }

  std::string dir_;
};

TEST_F(KeyFile, ThirtyTwoBytesOfMode0600AreTheKey) {
  const KeyLoad loaded = load_bus_key(write("bus.key", 32, 0600));
  ASSERT_TRUE(loaded.key) << loaded.error;
  EXPECT_EQ(loaded.key->bytes()[0], 0);
  EXPECT_EQ(loaded.key->bytes()[31], 31);
}

TEST_F(KeyFile, Mode0400IsStricterAndTaken) {
  EXPECT_TRUE(load_bus_key(write("bus.key", 32, 0400)).key);
}

TEST_F(KeyFile, Mode0644IsRefusedNamingTheModeAndTheFix) {
  const std::string path = write("bus.key", 32, 0644);
  const KeyLoad loaded = load_bus_key(path);
  EXPECT_FALSE(loaded.key);
  EXPECT_EQ(loaded.error, path +
                              ": mode 0644 lets others read the bus key; it must be 0600 or "
                              "stricter (chmod 600 " +
                              path + ")");
}

TEST_F(KeyFile, GroupReadableIsRefused) {
  const KeyLoad loaded = load_bus_key(write("bus.key", 32, 0640));
  EXPECT_FALSE(loaded.key);
  EXPECT_NE(loaded.error.find("mode 0640"), std::string::npos) << loaded.error;
}

TEST_F(KeyFile, WrongLengthsAreRefused) {
  for (const std::size_t size : {0, 16, 31, 33, 64}) {
    const std::string path = write("bus-" + std::to_string(size) + ".key", size, 0600);
    const KeyLoad loaded = load_bus_key(path);
    EXPECT_FALSE(loaded.key) << size;
    EXPECT_EQ(loaded.error.rfind(path + ": holds " + std::to_string(size) +
                                     " bytes; a bus key is exactly 32 random bytes",
                                 0),
              0u)
        << loaded.error;
  }
}

TEST_F(KeyFile, AFifoIsRefusedWithoutWaitingForAWriter) {
  const std::string path = dir_ + "/fifo.key";
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  const KeyLoad loaded = load_bus_key(path);  // a blocking open would hang the test here
  EXPECT_FALSE(loaded.key);
  EXPECT_EQ(loaded.error, path + ": the bus key must be a regular file; this is a FIFO");
}

TEST_F(KeyFile, ADirectoryAndADeviceAreRefused) {
  EXPECT_EQ(load_bus_key(dir_).error,
            dir_ + ": the bus key must be a regular file; this is a directory");
  EXPECT_EQ(load_bus_key("/dev/null").error,
            "/dev/null: the bus key must be a regular file; this is a character device");
}

TEST_F(KeyFile, AMissingFileSaysSo) {
  const KeyLoad loaded = load_bus_key(dir_ + "/none.key");
  EXPECT_FALSE(loaded.key);
  EXPECT_EQ(loaded.error, dir_ + "/none.key: cannot open the bus key: No such file or directory");
}

// A POSIX access ACL as Linux stores it: version 2, then (tag, permissions, id) entries.
std::vector<std::uint8_t> acl(std::initializer_list<std::array<std::uint32_t, 3>> entries) {
  std::vector<std::uint8_t> bytes = {2, 0, 0, 0};
  for (const auto& [tag, perm, id] : entries) {
    for (int i = 0; i < 2; ++i) bytes.push_back(static_cast<std::uint8_t>(tag >> (8 * i)));
    for (int i = 0; i < 2; ++i) bytes.push_back(static_cast<std::uint8_t>(perm >> (8 * i)));
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(id >> (8 * i)));
  }
  return bytes;
}
constexpr std::uint32_t kUserObj = 1, kUser = 2, kGroupObj = 4, kMask = 0x10, kOther = 0x20;
constexpr std::uint32_t kNoId = 0xffffffff;

// Sets the ACL; false where the file system has none (the test is then skipped).
bool set_acl(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  if (setxattr(path.c_str(), "system.posix_acl_access", bytes.data(), bytes.size(), 0) == 0) {
    return true;
  }
  EXPECT_EQ(errno, ENOTSUP);
  return false;
}

TEST_F(KeyFile, ASystemdCredentialReadableByThisUserThroughAnAclIsTaken) {
  // systemd writes a credential 0400, root's, and grants the service's user read with an ACL
  // entry; stat then shows the ACL's mask as the group's bits (0440). Here the entry names this
  // process's user.
  const std::string path = write("credential", 32, 0400);
  if (!set_acl(path, acl({{kUserObj, 4, kNoId},
                          {kUser, 4, geteuid()},
                          {kGroupObj, 0, kNoId},
                          {kMask, 4, kNoId},
                          {kOther, 0, kNoId}}))) {
    GTEST_SKIP() << "no ACLs on " << dir_;
  }
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  ASSERT_EQ(st.st_mode & 0777, 0440u);
  const KeyLoad loaded = load_bus_key(path);
  EXPECT_TRUE(loaded.key) << loaded.error;
}

TEST_F(KeyFile, AnAclGrantingAnotherUserOrTheGroupIsRefused) {
  const std::string other = write("other", 32, 0400);
  if (!set_acl(other, acl({{kUserObj, 4, kNoId},
                           {kUser, 4, geteuid() + 1},
                           {kGroupObj, 0, kNoId},
                           {kMask, 4, kNoId},
                           {kOther, 0, kNoId}}))) {
    GTEST_SKIP() << "no ACLs on " << dir_;
  }
  EXPECT_NE(load_bus_key(other).error.find("its ACL lets another user (uid " +
                                           std::to_string(geteuid() + 1) + ") read it"),
            std::string::npos);
  const std::string group = write("group", 32, 0400);
  ASSERT_TRUE(set_acl(group, acl({{kUserObj, 4, kNoId},
                                  {kUser, 4, geteuid()},
                                  {kGroupObj, 4, kNoId},
                                  {kMask, 4, kNoId},
                                  {kOther, 0, kNoId}})));
  EXPECT_NE(load_bus_key(group).error.find("its ACL lets a group read it"), std::string::npos);
}

TEST_F(KeyFile, AFileAnotherUserOwnsIsRefused) {
  const std::string path = write("theirs", 32, 0600);
  const uid_t them = geteuid() == 65534 ? 65533 : 65534;
  if (chown(path.c_str(), them, static_cast<gid_t>(-1)) != 0) {
    GTEST_SKIP() << "cannot give a file away here (not root)";
  }
  EXPECT_NE(load_bus_key(path).error.find("owned by uid " + std::to_string(them)),
            std::string::npos);
}

TEST(BusKey, AMovedFromKeyIsWiped) {
  std::array<std::uint8_t, kKeySize_bytes> bytes{};
  bytes.fill(0xab);
  BusKey key(bytes);
  const BusKey moved(std::move(key));
  EXPECT_EQ(moved.bytes()[5], 0xab);
  EXPECT_EQ(key.bytes()[5], 0);  // NOLINT(bugprone-use-after-move): the wipe is what is tested
}

}  // namespace
}  // namespace aloft::bus

#include "bus_key.hpp"

#include <sodium.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <vector>

namespace aloft::bus {

BusKey::BusKey(std::span<const std::uint8_t, kKeySize_bytes> bytes) {
  std::memcpy(bytes_.data(), bytes.data(), kKeySize_bytes);
}
BusKey::~BusKey() { sodium_memzero(bytes_.data(), bytes_.size()); }
BusKey::BusKey(const BusKey& other) : bytes_(other.bytes_) {}
BusKey& BusKey::operator=(const BusKey& other) {
  bytes_ = other.bytes_;
  return *this;
}
BusKey::BusKey(BusKey&& other) noexcept : bytes_(other.bytes_) {
  sodium_memzero(other.bytes_.data(), other.bytes_.size());
}
BusKey& BusKey::operator=(BusKey&& other) noexcept {
  if (this != &other) {
    bytes_ = other.bytes_;
    sodium_memzero(other.bytes_.data(), other.bytes_.size());
  }
  return *this;
}

namespace {

// Closes on every return path.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) close(fd);
  }
};

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string octal(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

// The Linux xattr form of a POSIX access ACL (linux/posix_acl_xattr.h): a version, then entries
// of tag, permissions and id, little-endian.
constexpr std::uint32_t kAclVersion = 2;
constexpr std::uint16_t kAclUser = 0x02, kAclGroupObj = 0x04, kAclGroup = 0x08, kAclMask = 0x10;

std::uint32_t little_endian(const std::uint8_t* bytes, int n) {
  std::uint32_t value = 0;
  for (int i = n - 1; i >= 0; --i) value = (value << 8) | bytes[i];
  return value;
}

// Empty when the file's ACL (if any) lets no one read it but its owner and `reader`; else why not.
// With an ACL, a stat's group bits are the ACL's mask, not the group's permissions: systemd gives
// a service's user its credential (0400, root's) by an ACL entry, which stat shows as 0440.
std::string acl_problem(int fd, mode_t mode, uid_t reader, bool& has_acl) {
  has_acl = false;
  std::vector<std::uint8_t> acl(4 + 8 * 64);
  const ssize_t size = fgetxattr(fd, "system.posix_acl_access", acl.data(), acl.size());
  if (size < 0) {
    if (errno == ENODATA || errno == ENOTSUP) return "";  // none: the mode is all there is
    return std::string("its ACL cannot be read: ") + std::strerror(errno);
  }
  if (size < 4 || (size - 4) % 8 != 0 || little_endian(acl.data(), 4) != kAclVersion) {
    return "its ACL is not one this program understands";
  }
  has_acl = true;
  std::uint16_t mask = (mode >> 3) & 7;
  for (ssize_t at = 4; at < size; at += 8) {
    if (little_endian(&acl[at], 2) == kAclMask) mask = little_endian(&acl[at + 2], 2) & 7;
  }
  for (ssize_t at = 4; at < size; at += 8) {
    const std::uint32_t tag = little_endian(&acl[at], 2);
    const std::uint32_t granted = little_endian(&acl[at + 2], 2) & mask;
    const std::uint32_t id = little_endian(&acl[at + 4], 4);
    if (granted == 0) continue;
    if (tag == kAclGroupObj || tag == kAclGroup) return "its ACL lets a group read it";
    if (tag == kAclUser && id != reader) {
      return "its ACL lets another user (uid " + std::to_string(id) + ") read it";
    }
  }
  return "";
}

}  // namespace

KeyLoad load_bus_key(const std::string& path) {
  KeyLoad result;
  const auto refuse = [&](const std::string& why) {
    result.error = path + ": " + why;
    return result;
  };
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  Fd file{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (file.fd < 0) return refuse(std::string("cannot open the bus key: ") + std::strerror(errno));
  struct stat st {};
  if (fstat(file.fd, &st) != 0) {
    return refuse(std::string("cannot stat the bus key: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    return refuse(std::string("the bus key must be a regular file; this is ") +
                  kind_of(st.st_mode));
  }
  const uid_t reader = geteuid();
  if (st.st_uid != 0 && st.st_uid != reader) {
    return refuse("owned by uid " + std::to_string(st.st_uid) +
                  ", neither root nor this "
                  "process's user (uid " +
                  std::to_string(reader) +
                  "): that user could read "
                  "or replace the bus key");
  }
  bool has_acl = false;
  const std::string acl = acl_problem(file.fd, st.st_mode, reader, has_acl);
  if (!acl.empty()) {
    return refuse(acl + " (getfacl " + path + "); only its owner may read the bus key");
  }
  const mode_t exposed = has_acl ? (st.st_mode & 007) : (st.st_mode & 077);
  if (exposed != 0) {
    return refuse("mode " + octal(st.st_mode) +
                  " lets others read the bus key; it must be 0600 "
                  "or stricter (chmod 600 " +
                  path + ")");
  }
  if (st.st_size != static_cast<off_t>(kKeySize_bytes)) {
    return refuse("holds " + std::to_string(st.st_size) + " bytes; a bus key is exactly " +
                  std::to_string(kKeySize_bytes) +
                  " random bytes (make one with: umask 077; "
                  "head -c 32 /dev/urandom > " +
                  path + ")");
  }
  std::array<std::uint8_t, kKeySize_bytes + 1> bytes{};
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = read(file.fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      sodium_memzero(bytes.data(), bytes.size());
      return refuse(std::string("cannot read the bus key: ") + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got != kKeySize_bytes) {  // it changed size while being read
    sodium_memzero(bytes.data(), bytes.size());
    return refuse("holds " + std::to_string(got) + " bytes as read; a bus key is exactly " +
                  std::to_string(kKeySize_bytes));
  }
  result.key.emplace(std::span<const std::uint8_t, kKeySize_bytes>(bytes.data(), kKeySize_bytes));
  sodium_memzero(bytes.data(), bytes.size());
  return result;
}

}  // namespace aloft::bus

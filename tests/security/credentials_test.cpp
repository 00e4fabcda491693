// checkEnclave (core/security/credentials.hpp): a valid enclave passes; each way of being
// invalid is refused with the file and the reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "security/credentials.hpp"
#include "security/keystore.hpp"
#include "security/pki.hpp"
#include "security/policy_xml.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using gw::sec::checkEnclave;

class Credentials : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = gw::test::tempDir() + "/cred-keystore";
    fs::remove_all(dir_);
    gw::sec::createKeystore(dir_);
    add("/gw/ok", 10, -3600);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void add(const std::string& path, double days, long long not_before_offset_s) {
    gw::sec::EnclaveSpec e;
    e.path = path;
    e.publish = {"/robot1/cmd_vel"};
    e.valid_days = days;
    e.not_before_offset_s = not_before_offset_s;
    gw::sec::addEnclave(dir_, e);
  }
  /// The message checkEnclave throws for `path` ("" when it passes).
  std::string refusal(const std::string& path) {
    try {
      checkEnclave(dir_, path);
      return "";
    } catch (const gw::InputError& e) {
      return e.what();
    }
  }
  std::string dir_;
};

TEST_F(Credentials, AValidEnclavePasses) {
  const auto c = checkEnclave(dir_, "/gw/ok");
  EXPECT_EQ(c.subject, "CN=/gw/ok");
  EXPECT_EQ(c.not_after.size(), 19u);
}

TEST_F(Credentials, AnExpiredCertificateIsRefusedWithItsDate) {
  add("/gw/expired", 0, -7200);  // valid from two hours ago until now
  const std::string why = refusal("/gw/expired");
  EXPECT_NE(why.find("gw/expired/cert.pem: certificate refused: expired on "), std::string::npos) << why;
}

TEST_F(Credentials, ACertificateNotYetValidIsRefused) {
  add("/gw/future", 10, 86400);
  const std::string why = refusal("/gw/future");
  EXPECT_NE(why.find("not valid before"), std::string::npos) << why;
}

TEST_F(Credentials, AMissingFileIsNamed) {
  fs::remove(fs::path(dir_) / "enclaves/gw/ok/permissions.p7s");
  const std::string why = refusal("/gw/ok");
  EXPECT_NE(why.find("enclaves/gw/ok/permissions.p7s: missing"), std::string::npos) << why;
  EXPECT_NE(refusal("/gw/none").find("missing: no enclave /gw/none"), std::string::npos);
}

TEST_F(Credentials, ACertificateOfAnotherCaIsRefused) {
  const std::string other = dir_ + "-other";
  fs::remove_all(other);
  gw::sec::createKeystore(other);
  fs::copy_file(fs::path(other) / "public/ca.cert.pem",
                fs::path(dir_) / "enclaves/gw/ok/identity_ca.cert.pem", fs::copy_options::overwrite_existing);
  std::string why = refusal("/gw/ok");
  EXPECT_NE(why.find("cert.pem: certificate refused: not signed by the identity CA"), std::string::npos)
      << why;
  fs::copy_file(fs::path(dir_) / "public/ca.cert.pem", fs::path(dir_) / "enclaves/gw/ok/identity_ca.cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(fs::path(other) / "public/ca.cert.pem",
                fs::path(dir_) / "enclaves/gw/ok/permissions_ca.cert.pem",
                fs::copy_options::overwrite_existing);
  why = refusal("/gw/ok");
  EXPECT_NE(why.find("governance.p7s: signature refused: not signed by the permissions CA"),
            std::string::npos)
      << why;
  fs::remove_all(other);
}

TEST_F(Credentials, AKeyOfAnotherEnclaveIsRefused) {
  add("/gw/other", 10, -3600);
  fs::copy_file(fs::path(dir_) / "enclaves/gw/other/key.pem", fs::path(dir_) / "enclaves/gw/ok/key.pem",
                fs::copy_options::overwrite_existing);
  EXPECT_NE(refusal("/gw/ok").find("key.pem: is not the private key of"), std::string::npos);
}

TEST_F(Credentials, PermissionsOfAnotherSubjectAreRefused) {
  add("/gw/other", 10, -3600);
  fs::copy_file(fs::path(dir_) / "enclaves/gw/other/permissions.p7s",
                fs::path(dir_) / "enclaves/gw/ok/permissions.p7s", fs::copy_options::overwrite_existing);
  EXPECT_NE(refusal("/gw/ok").find("permissions.p7s: grants nothing to CN=/gw/ok"), std::string::npos);
}

/// Replaces /gw/ok's permissions by ones valid [not_before, not_after], signed by the CA.
void resignPermissions(const std::string& ks, const std::string& not_before, const std::string& not_after) {
  gw::sec::Grant g;
  g.name = "/gw/ok";
  g.subject_name = "CN=/gw/ok";
  g.not_before = not_before;
  g.not_after = not_after;
  g.publish = {"rt/robot1/cmd_vel"};
  const std::string ca_path = ks + "/public/ca.cert.pem", key_path = ks + "/private/ca.key.pem";
  auto ca = gw::sec::parseCertificatePem(gw::readTextFile(ca_path), ca_path);
  auto key = gw::sec::parsePrivateKeyPem(gw::readTextFile(key_path), key_path);
  std::ofstream(ks + "/enclaves/gw/ok/permissions.p7s")
      << gw::sec::smimeSign(gw::sec::permissionsXml(g), ca.get(), key.get());
}

/// Now + offset_s as "YYYY-MM-DDTHH:MM:SS" in the time zone UTC + zone_h, with its suffix.
std::string timeIn(long long offset_s, int zone_h) {
  const std::time_t t = std::time(nullptr) + offset_s + zone_h * 3600;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char zone[8];
  std::snprintf(zone, sizeof zone, "%c%02d:00", zone_h < 0 ? '-' : '+', std::abs(zone_h));
  return std::string(buf) + zone;
}

struct Validity {
  std::string not_before, not_after;
  const char* refusal;  ///< "" when accepted
};
void PrintTo(const Validity& v, std::ostream* os) { *os << v.not_before << " .. " << v.not_after; }

class PermissionsValidity : public Credentials, public ::testing::WithParamInterface<Validity> {};

// The certificate is valid throughout; only the grant's validity changes.
TEST_P(PermissionsValidity, IsCheckedAgainstNowWithItsTimeZone) {
  resignPermissions(dir_, GetParam().not_before, GetParam().not_after);
  const std::string why = refusal("/gw/ok");
  if (*GetParam().refusal == 0)
    EXPECT_EQ(why, "");
  else
    EXPECT_NE(why.find(std::string("gw/ok/permissions.p7s: ") + GetParam().refusal), std::string::npos)
        << why;
}

INSTANTIATE_TEST_SUITE_P(
    Grants, PermissionsValidity,
    ::testing::Values(
        Validity{"2020-01-01T00:00:00", "2099-01-01T00:00:00", ""},
        Validity{"2020-01-01T00:00:00+00:00", "2099-01-01T00:00:00+00:00", ""},  // SROS2's isoformat
        Validity{"2020-01-01T00:00:00.5Z", "2099-01-01T00:00:00Z", ""},
        Validity{"2020-01-01T00:00:00", "2021-06-30T12:00:00Z",
                 "permissions refused: expired on 2021-06-30T12:00:00Z"},
        Validity{"2098-01-01T00:00:00", "2099-01-01T00:00:00", "permissions refused: not valid before 2098"},
        // Half an hour ago, written in UTC+2 (reads an hour and a half ahead): expired.
        Validity{"2020-01-01T00:00:00", timeIn(-1800, 2), "permissions refused: expired on "},
        // In half an hour, written in UTC-2 (reads an hour and a half back): valid.
        Validity{"2020-01-01T00:00:00", timeIn(1800, -2), ""},
        Validity{"2020-01-01", "2099-01-01T00:00:00",
                 "validity '2020-01-01'..'2099-01-01T00:00:00' is not a date and time"}));

}  // namespace

// checkEnclave (core/security/credentials.hpp): a valid enclave passes; each way of being
// invalid is refused with the file and the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "security/credentials.hpp"
#include "security/keystore.hpp"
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

}  // namespace

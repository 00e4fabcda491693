// The keystore (core/security/keystore.hpp) checked with OpenSSL directly, not with the
// module's own checker: the files parse, the chain verifies, the S/MIME signatures verify
// against the permissions CA, the permissions hold the given topics, keys are 0600.
#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "security/keystore.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

X509* readCert(const fs::path& p) {
  FILE* f = std::fopen(p.c_str(), "r");
  if (!f) return nullptr;
  X509* c = PEM_read_X509(f, nullptr, nullptr, nullptr);
  std::fclose(f);
  return c;
}

/// X509_verify_cert of `cert` against the single trust anchor `ca`; the error code (0 = ok).
int verifyChain(X509* cert, X509* ca) {
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store, cert, nullptr);
  const int ok = X509_verify_cert(ctx);
  const int err = ok == 1 ? 0 : X509_STORE_CTX_get_error(ctx);
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(store);
  return err;
}

/// PKCS7_verify of an S/MIME file against `ca`; the signed content, or "" when refused.
std::string smimeContent(const fs::path& p7s, X509* ca) {
  BIO* in = BIO_new_file(p7s.c_str(), "r");
  BIO* content = nullptr;
  PKCS7* p7 = in ? SMIME_read_PKCS7(in, &content) : nullptr;
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  BIO* out = BIO_new(BIO_s_mem());
  std::string text;
  if (p7 && PKCS7_verify(p7, nullptr, store, content, out, PKCS7_TEXT) == 1) {
    char* d = nullptr;
    const long n = BIO_get_mem_data(out, &d);
    text.assign(d, static_cast<std::size_t>(n));
  }
  BIO_free(out);
  X509_STORE_free(store);
  PKCS7_free(p7);
  BIO_free(content);
  BIO_free(in);
  return text;
}

/// S/MIME signs text in canonical form (CRLF line ends, RFC 5751 3.1.1): compared without CR.
std::string withoutCr(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '\r'), s.end());
  return s;
}

mode_t modeOf(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_mode & 0777;
}

class Keystore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(gw::test::tempDir()) / "keystore";
    fs::remove_all(dir_);
    gw::sec::createKeystore(dir_.string());
    gw::sec::EnclaveSpec e;
    e.path = "/grasp_workbench/controller";
    e.publish = {"/robot1/cmd_vel"};
    e.subscribe = {"/robot1/pose", "rt/robot1/status"};
    e.valid_days = 30;
    gw::sec::addEnclave(dir_.string(), e);
    enclave_ = dir_ / "enclaves/grasp_workbench/controller";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_, enclave_;
};

TEST_F(Keystore, HasSros2sLayout) {
  for (const char* f : {"public/ca.cert.pem", "public/identity_ca.cert.pem", "public/permissions_ca.cert.pem",
                        "private/ca.key.pem", "private/identity_ca.key.pem", "private/permissions_ca.key.pem",
                        "enclaves/governance.xml", "enclaves/governance.p7s"})
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  for (const char* f : {"cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem",
                        "governance.p7s", "permissions.xml", "permissions.p7s"})
    EXPECT_TRUE(fs::exists(enclave_ / f)) << f;
}

TEST_F(Keystore, KeysAreReadableByTheOwnerOnly) {
  EXPECT_EQ(modeOf(dir_ / "private/ca.key.pem"), 0600u);
  EXPECT_EQ(modeOf(enclave_ / "key.pem"), 0600u);
  EXPECT_EQ(modeOf(dir_ / "private"), 0700u);
}

TEST_F(Keystore, TheEnclaveCertificateIsAnEcdsaP256KeySignedByTheCa) {
  X509* ca = readCert(dir_ / "public/ca.cert.pem");
  X509* cert = readCert(enclave_ / "cert.pem");
  ASSERT_TRUE(ca && cert);
  EXPECT_EQ(verifyChain(cert, ca), 0) << X509_verify_cert_error_string(verifyChain(cert, ca));
  char cn[128] = "";
  X509_NAME_get_text_by_NID(X509_get_subject_name(cert), NID_commonName, cn, sizeof cn);
  EXPECT_STREQ(cn, "/grasp_workbench/controller");
  EVP_PKEY* pub = X509_get0_pubkey(cert);
  char group[64] = "";
  EVP_PKEY_get_group_name(pub, group, sizeof group, nullptr);
  EXPECT_STREQ(group, "prime256v1");
  // A certificate from another keystore's CA does not verify against this one.
  const fs::path other = dir_.string() + "-other";
  fs::remove_all(other);
  gw::sec::createKeystore(other.string());
  X509* other_ca = readCert(other / "public/ca.cert.pem");
  EXPECT_NE(verifyChain(cert, other_ca), 0);
  fs::remove_all(other);
  X509_free(other_ca);
  X509_free(cert);
  X509_free(ca);
}

TEST_F(Keystore, PoliciesAreSignedByThePermissionsCaAndHoldTheTopics) {
  X509* ca = readCert(enclave_ / "permissions_ca.cert.pem");
  ASSERT_TRUE(ca);
  const std::string gov = smimeContent(enclave_ / "governance.p7s", ca);
  EXPECT_EQ(withoutCr(gov), slurp(dir_ / "enclaves/governance.xml"));
  EXPECT_NE(gov.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(gov.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  const std::string perm = smimeContent(enclave_ / "permissions.p7s", ca);
  ASSERT_EQ(withoutCr(perm), slurp(enclave_ / "permissions.xml"));
  const std::size_t pub = perm.find("<publish>"), sub = perm.find("<subscribe>");
  ASSERT_NE(pub, std::string::npos);
  ASSERT_NE(sub, std::string::npos);
  const std::string pub_part = perm.substr(pub, sub - pub), sub_part = perm.substr(sub);
  EXPECT_NE(pub_part.find("<topic>rt/robot1/cmd_vel</topic>"), std::string::npos) << perm;
  EXPECT_EQ(pub_part.find("rt/robot1/pose"), std::string::npos) << perm;
  EXPECT_NE(sub_part.find("<topic>rt/robot1/pose</topic>"), std::string::npos) << perm;
  EXPECT_NE(sub_part.find("<topic>rt/robot1/status</topic>"), std::string::npos) << perm;
  EXPECT_NE(perm.find("<subject_name>CN=/grasp_workbench/controller</subject_name>"), std::string::npos);
  // Tampering with the signed content breaks the signature.
  std::string p7s = slurp(enclave_ / "permissions.p7s");
  p7s.replace(p7s.find("rt/robot1/cmd_vel"), 17, "rt/robot1/pose___");
  std::ofstream(dir_ / "tampered.p7s") << p7s;
  EXPECT_EQ(smimeContent(dir_ / "tampered.p7s", ca), "");
  X509_free(ca);
}

TEST_F(Keystore, NeverOverwritesAnExistingCa) {
  const std::string before = slurp(dir_ / "public/ca.cert.pem");
  EXPECT_THROW(gw::sec::createKeystore(dir_.string()), gw::InputError);
  EXPECT_EQ(slurp(dir_ / "public/ca.cert.pem"), before);
}

class BadEnclavePath : public ::testing::TestWithParam<const char*> {};

TEST_P(BadEnclavePath, IsRefused) {
  const std::string dir = gw::test::tempDir() + "/keystore-bad";
  fs::remove_all(dir);
  gw::sec::createKeystore(dir);
  gw::sec::EnclaveSpec e;
  e.path = GetParam();
  EXPECT_THROW(gw::sec::addEnclave(dir, e), gw::ParameterError);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Paths, BadEnclavePath,
                         ::testing::Values("", "/", "robot", "/a//b", "/a/", "/a b", "/../x", "/a;b"));

TEST(KeystoreMissing, AddEnclaveNamesTheMissingCa) {
  gw::sec::EnclaveSpec e;
  e.path = "/x";
  try {
    gw::sec::addEnclave(gw::test::tempDir() + "/no-such-keystore", e);
    FAIL();
  } catch (const gw::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("public/ca.cert.pem: missing"), std::string::npos) << err.what();
  }
}

}  // namespace

#include "security/pki.hpp"

#include <openssl/bn.h>
#include <openssl/ec.h>
#include <openssl/pem.h>
#include <openssl/x509v3.h>

#include <cmath>
#include <ctime>

#include "common/error.hpp"

namespace gw::sec {
namespace {

[[noreturn]] void fail(const std::string& what) { throw Error(what + ": " + opensslErrors()); }

void addExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer ? issuer : cert, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || !X509_add_ext(cert, ext, -1)) fail(std::string("certificate extension ") + value);
  X509_EXTENSION_free(ext);
}

void setRandomSerial(X509* cert) {
  BIGNUM* bn = BN_new();
  if (!bn || !BN_rand(bn, 159, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) ||
      !BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert))) {
    BN_free(bn);
    fail("certificate serial number");
  }
  BN_free(bn);
}

}  // namespace

PkeyPtr generateP256Key() {
  PkeyPtr k(EVP_EC_gen("P-256"));
  if (!k) fail("cannot generate an ECDSA P-256 key");
  return k;
}

X509Ptr makeCertificate(const CertificateSpec& spec, EVP_PKEY* subject_key, X509* issuer,
                        EVP_PKEY* issuer_key) {
  X509Ptr c(X509_new());
  if (!c || !X509_set_version(c.get(), 2)) fail("cannot create a certificate");
  setRandomSerial(c.get());
  std::time_t now = std::time(nullptr);
  const long valid_s = std::lround(spec.valid_days * 86400.0);
  if (!X509_time_adj_ex(X509_getm_notBefore(c.get()), 0, static_cast<long>(spec.not_before_offset_s), &now) ||
      !X509_time_adj_ex(X509_getm_notAfter(c.get()), 0, valid_s, &now))
    fail("certificate validity");
  X509_NAME* name = X509_get_subject_name(c.get());
  const auto* cn = reinterpret_cast<const unsigned char*>(spec.common_name.c_str());
  if (!X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, cn, -1, -1, 0))
    fail("certificate subject '" + spec.common_name + "'");
  if (!X509_set_issuer_name(c.get(), issuer ? X509_get_subject_name(issuer) : name) ||
      !X509_set_pubkey(c.get(), subject_key))
    fail("certificate issuer or key");
  if (spec.is_ca) {
    addExtension(c.get(), issuer, NID_basic_constraints, "critical,CA:TRUE,pathlen:1");
    addExtension(c.get(), issuer, NID_key_usage, "critical,digitalSignature,keyCertSign,cRLSign");
  } else {
    addExtension(c.get(), issuer, NID_basic_constraints, "critical,CA:FALSE");
    addExtension(c.get(), issuer, NID_key_usage, "critical,digitalSignature");
  }
  addExtension(c.get(), issuer, NID_subject_key_identifier, "hash");
  if (!X509_sign(c.get(), issuer_key, EVP_sha256())) fail("cannot sign the certificate");
  return c;
}

std::string certificatePem(X509* cert) {
  BioPtr b(BIO_new(BIO_s_mem()));
  if (!b || !PEM_write_bio_X509(b.get(), cert)) fail("cannot encode a certificate");
  return bioText(b.get());
}

std::string privateKeyPem(EVP_PKEY* key) {
  BioPtr b(BIO_new(BIO_s_mem()));
  if (!b || !PEM_write_bio_PrivateKey(b.get(), key, nullptr, nullptr, 0, nullptr, nullptr))
    fail("cannot encode a private key");
  return bioText(b.get());
}

X509Ptr parseCertificatePem(const std::string& pem, const std::string& path) {
  BioPtr b = memBio(pem);
  X509Ptr c(PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr));
  if (!c) throw InputError(path, "not a PEM X.509 certificate (" + opensslErrors() + ")");
  return c;
}

PkeyPtr parsePrivateKeyPem(const std::string& pem, const std::string& path) {
  BioPtr b = memBio(pem);
  PkeyPtr k(PEM_read_bio_PrivateKey(b.get(), nullptr, nullptr, nullptr));
  if (!k) throw InputError(path, "not a PEM private key (" + opensslErrors() + ")");
  return k;
}

std::string smimeSign(const std::string& document, X509* signer, EVP_PKEY* key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT;
  BioPtr in = memBio(document);
  Pkcs7Ptr p7(PKCS7_sign(signer, key, nullptr, in.get(), flags));
  if (!p7) fail("cannot sign the document (S/MIME)");
  BioPtr again = memBio(document);  // the detached content, written beside the signature
  BioPtr out(BIO_new(BIO_s_mem()));
  if (!out || !SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags)) fail("cannot write S/MIME");
  return bioText(out.get());
}

std::string isoTime(const ASN1_TIME* t) {
  struct tm tm {};
  if (!ASN1_TIME_to_tm(t, &tm)) return "?";
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string subjectText(X509* cert) {
  BioPtr b(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(b.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return bioText(b.get());
}

}  // namespace gw::sec

#pragma once
// Owners of OpenSSL objects (std::unique_ptr with their free functions) and the text of
// OpenSSL's error queue, for the security module's messages.
#include <memory>
#include <string>

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

namespace gw::sec {

template <typename T, void (*Free)(T*)>
struct OsslDeleter {
  void operator()(T* p) const { Free(p); }
};
inline void freeBio(BIO* b) { BIO_free_all(b); }

using PkeyPtr = std::unique_ptr<EVP_PKEY, OsslDeleter<EVP_PKEY, EVP_PKEY_free>>;
using X509Ptr = std::unique_ptr<X509, OsslDeleter<X509, X509_free>>;
using BioPtr = std::unique_ptr<BIO, OsslDeleter<BIO, freeBio>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, OsslDeleter<PKCS7, PKCS7_free>>;
using StorePtr = std::unique_ptr<X509_STORE, OsslDeleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, OsslDeleter<X509_STORE_CTX, X509_STORE_CTX_free>>;

/// OpenSSL's queued errors as one line ("error:...; error:..."), emptying the queue;
/// "no OpenSSL error" when the queue is empty.
std::string opensslErrors();

/// A read-only memory BIO over `data` (which must outlive it).
BioPtr memBio(const std::string& data);
/// The bytes written so far to a memory BIO.
std::string bioText(BIO* b);

}  // namespace gw::sec

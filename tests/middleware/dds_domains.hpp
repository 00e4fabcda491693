#pragma once
// The DDS domain of every test that joins DDS, one per test: CTest runs tests in parallel
// processes, and two tests on one domain meet (one test's robot obeys the other's
// controller, one's poses reach the other's staleness check). A new DDS test takes a new
// name here; two names with one id do not compile. Secured domains are <= 230 (Cyclone
// DDS 0.10's access control, security/policy_xml.hpp); the benchmarks use 228..231.
#include <array>

namespace gw::test::domain {

inline constexpr int kWireFormat = 201;
inline constexpr int kCodecsRoundTrip = 202, kCodecsImages = 203;
inline constexpr int kTwoProcessLoop = 204, kTwoProcessWatchdog = 205;
inline constexpr int kWatchdog = 206;
inline constexpr int kRos2Names = 207;
inline constexpr int kFrameSourcePairs = 208, kFrameSourceScheme = 209, kFrameSourceTrack = 210;
inline constexpr int kWorkbenchRobot = 211;
inline constexpr int kSecureUnauthenticated = 212, kSecureNoPublishPermission = 213, kSecureExpired = 214,
                     kSecureNoKeystore = 215, kSecureMissingEnclave = 216;
inline constexpr int kSecureLoop = 217, kSecureTwoControllers = 218;
inline constexpr int kStalenessFresh = 219, kStalenessStale = 220, kStalenessRecovers = 221,
                     kStalenessNever = 222;
inline constexpr int kWorkbenchSecured = 223, kWorkbenchSessionFile = 224;
inline constexpr int kSecureOwnerLost = 225, kSecureTrack = 226, kSros2Enclave = 227, kSecureForeignCa = 200,
                     kSecureOwnerLiveliness = 199;

inline constexpr std::array kAll = {kWireFormat,
                                    kCodecsRoundTrip,
                                    kCodecsImages,
                                    kTwoProcessLoop,
                                    kTwoProcessWatchdog,
                                    kWatchdog,
                                    kRos2Names,
                                    kFrameSourcePairs,
                                    kFrameSourceScheme,
                                    kFrameSourceTrack,
                                    kWorkbenchRobot,
                                    kSecureUnauthenticated,
                                    kSecureNoPublishPermission,
                                    kSecureExpired,
                                    kSecureNoKeystore,
                                    kSecureMissingEnclave,
                                    kSecureLoop,
                                    kSecureTwoControllers,
                                    kStalenessFresh,
                                    kStalenessStale,
                                    kStalenessRecovers,
                                    kStalenessNever,
                                    kWorkbenchSecured,
                                    kWorkbenchSessionFile,
                                    kSecureOwnerLost,
                                    kSecureTrack,
                                    kSros2Enclave,
                                    kSecureForeignCa,
                                    kSecureOwnerLiveliness};

constexpr bool allDistinct() {
  for (std::size_t i = 0; i < kAll.size(); ++i)
    for (std::size_t j = i + 1; j < kAll.size(); ++j)
      if (kAll[i] == kAll[j]) return false;
  for (const int d : kAll)
    if (d < 0 || d >= 228) return false;  // 228..231: the benchmarks
  return true;
}
static_assert(allDistinct(), "two DDS tests share a domain (or one takes a benchmark's)");

}  // namespace gw::test::domain

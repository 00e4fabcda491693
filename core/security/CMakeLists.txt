# Keys, certificates and signed policies of DDS Security (SROS2 keystore layout), with
# OpenSSL's libcrypto (libssl-dev): no cryptography of our own.
gw_core_module(security DEPS common)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(gw_security PUBLIC OpenSSL::Crypto)

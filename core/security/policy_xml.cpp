#include "security/policy_xml.hpp"

#include <cctype>
#include <sstream>

#include "common/error.hpp"

namespace gw::sec {
namespace {

const char* kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
const char* kDomains =
    "<domains>\n"
    "          <id_range>\n"
    "            <min>0</min>\n"
    "            <max>230</max>\n"
    "          </id_range>\n"
    "        </domains>\n";

void topicList(std::ostringstream& s, const char* element, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  s << "        <" << element << ">\n          <topics>\n";
  for (const auto& t : topics) s << "            <topic>" << t << "</topic>\n";
  s << "          </topics>\n        </" << element << ">\n";
}

}  // namespace

std::string governanceXml() {
  std::ostringstream s;
  s << kHeader
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
       "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
       "omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n"
       "    <domain_rule>\n"
       "      "
    << kDomains
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "      <enable_join_access_control>true</enable_join_access_control>\n"
       "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "      <rtps_protection_kind>SIGN</rtps_protection_kind>\n"
       "      <topic_access_rules>\n"
       "        <topic_rule>\n"
       "          <topic_expression>*</topic_expression>\n"
       "          <enable_discovery_protection>true</enable_discovery_protection>\n"
       "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "          <enable_read_access_control>true</enable_read_access_control>\n"
       "          <enable_write_access_control>true</enable_write_access_control>\n"
       "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
       "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
       "        </topic_rule>\n"
       "      </topic_access_rules>\n"
       "    </domain_rule>\n"
       "  </domain_access_rules>\n"
       "</dds>\n";
  return s.str();
}

std::string permissionsXml(const Grant& g) {
  std::ostringstream s;
  s << kHeader
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
       "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
       "omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n"
    << "    <grant name=\"" << g.name << "\">\n"
    << "      <subject_name>" << g.subject_name << "</subject_name>\n"
    << "      <validity>\n        <not_before>" << g.not_before << "</not_before>\n        <not_after>"
    << g.not_after << "</not_after>\n      </validity>\n"
    << "      <allow_rule>\n        " << kDomains;
  topicList(s, "publish", g.publish);
  topicList(s, "subscribe", g.subscribe);
  s << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return s.str();
}

std::string ddsTopicName(const std::string& topic) {
  if (topic.empty()) throw ParameterError("empty topic name");
  for (const char c : topic)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '*' || c == '?'))
      throw ParameterError("topic '" + topic +
                           "': only letters, digits, _, / and the patterns * ? are allowed");
  if (topic[0] == '/') return "rt" + topic;
  return topic;  // already a DDS name or pattern
}

}  // namespace gw::sec

// A ParaView state file (.pvsm, the XML that ParaView's File > Load State reads) written from C++:
// proxies by group and type, each with the properties it sets; every property not named keeps
// ParaView's default. No Python is needed to make or to load it (Debian's python3-paraview conflicts
// with the python3-vtk9 the build uses). The layout of the file (Proxy, Property, Element,
// ProxyCollection) is ParaView's server-manager state format, version 5.11.
#ifndef LIGGGHTS_ROUGH_VTK_PVSM_H
#define LIGGGHTS_ROUGH_VTK_PVSM_H

#include <cstdio>
#include <string>
#include <vector>

namespace pvsm {

inline std::string escaped(const std::string &s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

inline std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

class Proxy {
 public:
  Proxy(std::string group, std::string type, int id, int servers, std::string name)
      : group_(std::move(group)), type_(std::move(type)), name_(std::move(name)), id_(id),
        servers_(servers) {}
  int id() const { return id_; }
  const std::string &group() const { return group_; }
  const std::string &name() const { return name_; }

  Proxy &values(const std::string &property, const std::vector<std::string> &elements) {
    std::string p = "      <Property name=\"" + property + "\" id=\"" + std::to_string(id_) + "." +
                    property + "\" number_of_elements=\"" + std::to_string(elements.size()) + "\">";
    for (std::size_t k = 0; k < elements.size(); ++k)
      p += "<Element index=\"" + std::to_string(k) + "\" value=\"" + escaped(elements[k]) + "\"/>";
    body_ += p + "</Property>\n";
    return *this;
  }
  Proxy &numbers(const std::string &property, const std::vector<double> &v) {
    std::vector<std::string> e;
    for (double x : v) e.push_back(number(x));
    return values(property, e);
  }
  Proxy &text(const std::string &property, const std::string &v) { return values(property, {v}); }
  Proxy &proxies(const std::string &property, const std::vector<int> &ids, bool output_port = false) {
    std::string p = "      <Property name=\"" + property + "\" id=\"" + std::to_string(id_) + "." +
                    property + "\" number_of_elements=\"" + std::to_string(ids.size()) + "\">";
    for (int i : ids)
      p += "<Proxy value=\"" + std::to_string(i) + "\"" + (output_port ? " output_port=\"0\"" : "") +
           "/>";
    body_ += p + "</Property>\n";
    return *this;
  }
  // A view layout holds its views as a <Layout> element, not a property.
  Proxy &layout_of(int view) {
    body_ += "      <Layout number_of_elements=\"1\"><Item direction=\"0\" fraction=\"0.5\" view=\"" +
             std::to_string(view) + "\"/></Layout>\n";
    return *this;
  }
  std::string xml() const {
    return "    <Proxy group=\"" + group_ + "\" type=\"" + type_ + "\" id=\"" + std::to_string(id_) +
           "\" servers=\"" + std::to_string(servers_) + "\">\n" + body_ + "    </Proxy>\n";
  }

 private:
  std::string group_, type_, name_, body_;
  int id_, servers_;
};

// The state: its proxies and, for each, the collection ParaView registers it in (by name).
class State {
 public:
  Proxy &add(Proxy p, const std::string &collection) {
    proxies_.push_back(std::move(p));
    collections_.push_back(collection);
    return proxies_.back();
  }
  std::string xml() const {
    std::string out = "<ParaView>\n  <ServerManagerState version=\"5.11.0\">\n";
    for (const auto &p : proxies_) out += p.xml();
    std::vector<std::string> done;
    for (std::size_t k = 0; k < proxies_.size(); ++k) {
      const std::string &c = collections_[k];
      bool seen = false;
      for (const auto &d : done) seen = seen || d == c;
      if (seen) continue;
      done.push_back(c);
      out += "    <ProxyCollection name=\"" + c + "\">";
      for (std::size_t j = k; j < proxies_.size(); ++j)
        if (collections_[j] == c)
          out += "<Item id=\"" + std::to_string(proxies_[j].id()) + "\" name=\"" +
                 escaped(proxies_[j].name()) + "\"/>";
      out += "</ProxyCollection>\n";
    }
    return out + "  </ServerManagerState>\n</ParaView>\n";
  }

 private:
  std::vector<Proxy> proxies_;  // (a vector: add() returns a reference valid until the next add)
  std::vector<std::string> collections_;
};

}  // namespace pvsm

#endif

// Parameter validation: every rule, and the message naming parameter and range.
#include "closures/Parameters.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace cl = gc::closures;

TEST(Parameters, Table1DefaultsAreValid) {
    EXPECT_NO_THROW(cl::validate(cl::ModelParameters{}));
    EXPECT_NO_THROW(cl::validate(cl::Material{}));
    const cl::ModelParameters p;
    EXPECT_DOUBLE_EQ(p.a, 0.11);
    EXPECT_DOUBLE_EQ(p.b, 2.0);
    EXPECT_DOUBLE_EQ(p.cc, 0.585);
    EXPECT_DOUBLE_EQ(p.K, 1e8);
    EXPECT_DOUBLE_EQ(p.tauP.cm, p.c0);
}

namespace {

struct Case {
    const char* name;
    std::function<void(cl::ModelParameters&)> spoil;
    const char* allowed;
};

}  // namespace

TEST(Parameters, EachRuleRejectsAndNamesTheParameter) {
    const Case cases[] = {
        {"a", [](auto& p) { p.a = -0.1; }, ">= 0"},
        {"b", [](auto& p) { p.b = 0.0; }, "> 0"},
        {"I_o", [](auto& p) { p.I0 = -1; }, ">= 0"},
        {"eta_1", [](auto& p) { p.eta1 = 0; }, "> 0"},
        {"eta_2", [](auto& p) { p.eta2 = 0.4; }, ">= eta_1 (0.43)"},
        {"c_o", [](auto& p) { p.c0 = 0.6; }, "0 < c_o < c_c (0.585)"},
        {"c_c", [](auto& p) { p.cc = 0.65; }, "c_o (0.55) < c_c < c_rcp (0.64)"},
        {"c_rcp", [](auto& p) { p.crcp = 1.2; p.cc = 0.585; }, "c_c (0.585) < c_rcp < 1"},
        {"K", [](auto& p) { p.K = -1; }, ">= 0"},
        {"chi", [](auto& p) { p.chi = 0; }, "> 0"},
        {"C_e3", [](auto& p) { p.Ce3 = -1; }, ">= 0"},
        {"sigma_c", [](auto& p) { p.sigmaC = 0; }, "> 0"},
        {"n", [](auto& p) { p.tauP.n = 0; }, "> 0"},
        {"a_E", [](auto& p) { p.tauP.aE = 0; }, "> 0"},
        {"b_E", [](auto& p) { p.tauP.bE = -1; }, ">= 0"},
        {"c_m", [](auto& p) { p.tauP.cm = 1.0; }, "0 < c_m < 1"},
    };
    for (const auto& c : cases) {
        cl::ModelParameters p;
        c.spoil(p);
        try {
            cl::validate(p);
            ADD_FAILURE() << c.name << " was accepted";
        } catch (const cl::ParameterError& e) {
            EXPECT_EQ(e.name(), c.name);
            EXPECT_NE(std::string(e.what()).find(c.allowed), std::string::npos)
                << "message: " << e.what();
            EXPECT_NE(std::string(e.what()).find(std::string("'") + c.name + "'"),
                      std::string::npos);
        }
    }
}

TEST(Parameters, MaterialRules) {
    cl::Material m;
    m.d = -1;
    EXPECT_THROW(cl::validate(m), cl::ParameterError);
    m = {};
    m.rhoS = 1000;
    try {
        cl::validate(m);
        FAIL();
    } catch (const cl::ParameterError& e) {
        EXPECT_STREQ(e.what(), "parameter 'rho_s' = 1000 is out of range: allowed > rho_f (1010)");
    }
}

# MockItNow with make and pkg-config only (no CMake): `make check`.
# Needs an installed MockItNow on PKG_CONFIG_PATH (mockitnow.pc).
CXX ?= g++
CXXFLAGS ?= -O2
PKG_CONFIG ?= pkg-config
# gcc or clang: which instrument_cflags_* variable of mockitnow.pc to use.
COMPILER ?= $(if $(findstring clang,$(shell $(CXX) --version)),clang,gcc)

# The code under test gets the hook flags; the test gets the headers and library.
INSTRUMENT := $(shell $(PKG_CONFIG) --variable=instrument_cflags_$(COMPILER) mockitnow)
MOCKITNOW_CFLAGS := $(shell $(PKG_CONFIG) --cflags mockitnow)
MOCKITNOW_LIBS := $(shell $(PKG_CONFIG) --libs mockitnow)

CODE_UNDER_TEST := sensor.o heating.o
# Windows compilers (mingw-w64) name the program test_heating.exe.
EXE ?= $(if $(findstring mingw,$(shell $(CXX) -dumpmachine)),.exe,)
PROGRAM := test_heating$(EXE)

$(PROGRAM): test_heating.o $(CODE_UNDER_TEST)
	$(CXX) $(LDFLAGS) -o $@ $(filter %.o,$^) $(MOCKITNOW_LIBS)

$(CODE_UNDER_TEST): %.o: %.cpp sensor.h
	$(CXX) -std=c++17 $(CXXFLAGS) $(INSTRUMENT) -c $< -o $@

test_heating.o: test_heating.cpp sensor.h
	$(CXX) -std=c++17 $(CXXFLAGS) $(MOCKITNOW_CFLAGS) -c $< -o $@

# RUN: a wrapper for the test, e.g. RUN=qemu-i386 for a -m32 build.
check: $(PROGRAM)
	$(RUN) ./$(PROGRAM)

clean:
	rm -f test_heating test_heating.exe *.o

.PHONY: check clean

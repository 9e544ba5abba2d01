# SPDX-License-Identifier: BSD-2-Clause
# impactsph with PETSc's own makefile system, the way centres with their own PETSc
# stacks build:
#
#   make -C makefiles PETSC_DIR=/usr/lib/petsc [PETSC_ARCH=...] [-j2]
#   make -C makefiles PETSC_DIR=... check                  # a few short checks of what was built
#   make -C makefiles PETSC_DIR=... install PREFIX=/opt/impactsph
#   make -C makefiles help
#
# Builds what the CMake build builds:
#   OBJDIR/libimpactsph.a        the engine: every src/**/*.cpp outside src/app, src/impact and
#                                src/verification (PETSc's CXX, CXX_FLAGS, CXXPPFLAGS, PETSC_LIB; the
#                                code version of `git describe`, as CMake)
#   OBJDIR/libimpactsph_impact.a, OBJDIR/libimpactsph_verification.a   the packages: src/impact/**,
#                                src/verification/**
#   BINDIR/impactsph             src/app/*.cpp;  BINDIR/impactsph-bench: every bench/*.cpp
#   OBJDIR/libimpactsph_model.a  the impact model (model/, C interface; no PETSc, no MPI: MODEL_CXX)
#   BINDIR/impactsph-model       its command line (MODEL_CC)
#   OBJDIR/libimpactsph_fit.a    the study fits (fit/, Eigen); BINDIR/impactsph-fit
#   OBJDIR/fortran/impactsph_model.mod, OBJDIR/libimpactsph_model_fortran.a,
#   BINDIR/impactsph-model-fortran  the Fortran module and example, when MODEL_FC (gfortran) exists
# Overridable:
#   OBJDIR, BINDIR   where objects / binaries go (default: makefiles/obj, makefiles/bin)
#   SRCDIR           the source tree (default: the directory above this makefile)
#   EIGEN_INCLUDE    Eigen's include flag (default: pkg-config eigen3, else /usr/include/eigen3)
#   HDF5_INCLUDE     HDF5's include flag when PETSc's does not give it (default: pkg-config hdf5-openmpi)
#   IMPACTSPH_OPTFLAGS  optimisation (default -O3 -DNDEBUG, as the CMake Release build)
#   MODEL_CC, MODEL_CXX, MODEL_FC  compilers of the model, fit and Fortran parts (default cc, c++,
#                    gfortran if found: not PETSc's MPI wrappers, so the model needs no MPI)
#   PREFIX, DESTDIR  install location (default /usr/local); LIBDIR, INCLUDEDIR, DATADIR below PREFIX
#   MPIEXEC_FLAGS    extra mpiexec flags of `check` (as root: --allow-run-as-root)
#   CHECKDIR         where `check` runs (default OBJDIR/check)
# Targets: all (default), lib (the engine and the packages), impactsph, impactsph-bench, model, fit, fortran, check, install,
# help, clean-impactsph (also run by clean).

MAKEFILE_DIR := $(dir $(abspath $(lastword $(MAKEFILE_LIST))))
SRCDIR ?= $(abspath $(MAKEFILE_DIR)..)
OBJDIR ?= $(MAKEFILE_DIR)obj
BINDIR ?= $(MAKEFILE_DIR)bin

.DEFAULT_GOAL := all

ifeq ($(filter help,$(MAKECMDGOALS)),)
ifeq ($(strip $(PETSC_DIR)),)
  $(error PETSC_DIR is not set: make -C makefiles PETSC_DIR=/path/to/petsc [PETSC_ARCH=arch] (make -C makefiles help))
endif
ifeq ($(wildcard $(PETSC_DIR)/lib/petsc/conf/variables),)
  $(error $(PETSC_DIR)/lib/petsc/conf/variables not found: is PETSC_DIR=$(PETSC_DIR) a PETSc installation?)
endif
include $(PETSC_DIR)/lib/petsc/conf/variables
include $(PETSC_DIR)/lib/petsc/conf/rules
endif

EIGEN_INCLUDE ?= $(or $(shell pkg-config --cflags eigen3 2>/dev/null),-I/usr/include/eigen3)
HDF5_INCLUDE ?= $(shell pkg-config --cflags hdf5-openmpi 2>/dev/null)
IMPACTSPH_OPTFLAGS ?= -O3 -DNDEBUG
# Later flags win over PETSc's CXX_FLAGS: C++17 instead of its -std=c++11; fast-math (if the
# stack uses it) undone, then the value-preserving flags of CMakeLists.txt, so that this build
# sums the same bits as the CMake one.
CXXFLAGS += -std=c++17 $(IMPACTSPH_OPTFLAGS) -fno-fast-math -fno-math-errno -fno-trapping-math -ffp-contract=off
CXXPPFLAGS += -I$(SRCDIR)/include $(EIGEN_INCLUDE) $(HDF5_INCLUDE) -I$(OBJDIR)/generated

# The model, the fits and the Fortran module: plain compilers, the CMake build's flags.
MODEL_CC ?= cc
MODEL_CXX ?= c++
MODEL_FC ?= $(shell command -v gfortran 2>/dev/null)
MODEL_CFLAGS ?= $(IMPACTSPH_OPTFLAGS) -fPIC -Wall -Wextra
MODEL_CXXFLAGS ?= -std=c++17 $(IMPACTSPH_OPTFLAGS) -fPIC -Wall -Wextra
MODEL_FFLAGS ?= $(IMPACTSPH_OPTFLAGS) -fPIC
# What a C or Fortran link of the static C++ model library adds (impactsph-model.pc too).
MODEL_CXX_RUNTIME ?= -lstdc++ -lm

ALL_SRCS := $(sort $(shell find $(SRCDIR)/src -name '*.cpp'))
APP_SRCS := $(filter $(SRCDIR)/src/app/%,$(ALL_SRCS))
IMPACT_SRCS := $(filter $(SRCDIR)/src/impact/%,$(ALL_SRCS))
VERIFICATION_SRCS := $(filter $(SRCDIR)/src/verification/%,$(ALL_SRCS))
LIB_SRCS := $(filter-out $(APP_SRCS) $(IMPACT_SRCS) $(VERIFICATION_SRCS),$(ALL_SRCS))
LIB_OBJS := $(patsubst $(SRCDIR)/%.cpp,$(OBJDIR)/%.o,$(LIB_SRCS))
IMPACT_OBJS := $(patsubst $(SRCDIR)/%.cpp,$(OBJDIR)/%.o,$(IMPACT_SRCS))
VERIFICATION_OBJS := $(patsubst $(SRCDIR)/%.cpp,$(OBJDIR)/%.o,$(VERIFICATION_SRCS))
APP_OBJ := $(patsubst $(SRCDIR)/%.cpp,$(OBJDIR)/%.o,$(APP_SRCS))
BENCH_OBJ := $(patsubst $(SRCDIR)/%.cpp,$(OBJDIR)/%.o,$(sort $(wildcard $(SRCDIR)/bench/*.cpp)))
LIBIMPACTSPH := $(OBJDIR)/libimpactsph.a
LIBIMPACT := $(OBJDIR)/libimpactsph_impact.a
LIBVERIFICATION := $(OBJDIR)/libimpactsph_verification.a
MODEL_OBJ := $(OBJDIR)/model/impact_model.o
LIBMODEL := $(OBJDIR)/libimpactsph_model.a
MODEL_CLI_OBJ := $(OBJDIR)/model/impactsph_model_cli.o
FIT_OBJS := $(OBJDIR)/fit/fit.o $(OBJDIR)/fit/convergence.o
LIBFIT := $(OBJDIR)/libimpactsph_fit.a
FIT_CLI_OBJ := $(OBJDIR)/fit/impactsph_fit.o
FMODDIR := $(OBJDIR)/fortran
FMOD_OBJ := $(FMODDIR)/impactsph_model.o
LIBMODEL_FORTRAN := $(OBJDIR)/libimpactsph_model_fortran.a
VERSION_HEADER := $(OBJDIR)/generated/impactsph_version.h
PROJECT_VERSION := $(shell sed -n 's/^project.impactsph VERSION \([0-9.]*\).*/\1/p' $(SRCDIR)/CMakeLists.txt)

EXES := $(BINDIR)/impactsph $(BINDIR)/impactsph-bench $(BINDIR)/impactsph-model $(BINDIR)/impactsph-fit
LIBS := $(LIBIMPACTSPH) $(LIBIMPACT) $(LIBVERIFICATION) $(LIBMODEL) $(LIBFIT)
ifneq ($(strip $(MODEL_FC)),)
  EXES += $(BINDIR)/impactsph-model-fortran
  LIBS += $(LIBMODEL_FORTRAN)
  FORTRAN := fortran
endif

.PHONY: all lib impactsph impactsph-bench model fit fortran check install help clean-impactsph FORCE
all: $(EXES) $(LIBS)
lib: $(LIBIMPACTSPH) $(LIBIMPACT) $(LIBVERIFICATION)
impactsph: $(BINDIR)/impactsph
impactsph-bench: $(BINDIR)/impactsph-bench
model: $(LIBMODEL) $(BINDIR)/impactsph-model
fit: $(LIBFIT) $(BINDIR)/impactsph-fit
fortran: $(if $(FORTRAN),$(LIBMODEL_FORTRAN) $(BINDIR)/impactsph-model-fortran)

# The code version recorded in summaries and checkpoints, as cmake/version.cmake writes it:
# the project version plus `git describe` of SRCDIR; rewritten only when its text changes.
$(VERSION_HEADER): FORCE
	@mkdir -p $(@D)
	@v="$(PROJECT_VERSION)"; d=`git -C "$(SRCDIR)" describe --always --dirty --tags 2>/dev/null`; \
	 if [ -n "$$d" ]; then v="$$v+git.$$d"; fi; \
	 echo "#define IMPACTSPH_VERSION \"$$v\"" > $@.new; \
	 if cmp -s $@.new $@; then rm -f $@.new; else mv $@.new $@; echo "code version $$v"; fi
$(OBJDIR)/src/core/version.o: $(VERSION_HEADER)

# PETSC_CXXCOMPILE_SINGLE with the object placed under OBJDIR; CXX_DEPFLAGS (-MMD -MP) writes .d files.
$(OBJDIR)/src/%.o: $(SRCDIR)/src/%.cpp
	@mkdir -p $(@D)
	$(CXX) -o $@ -c $(CXX_FLAGS) $(CXXFLAGS) $(CXXCPPFLAGS) $(CXX_DEPFLAGS) $<
$(OBJDIR)/bench/%.o: $(SRCDIR)/bench/%.cpp
	@mkdir -p $(@D)
	$(CXX) -o $@ -c $(CXX_FLAGS) $(CXXFLAGS) $(CXXCPPFLAGS) $(CXX_DEPFLAGS) $<

$(LIBIMPACTSPH): $(LIB_OBJS)
$(LIBIMPACT): $(IMPACT_OBJS)
$(LIBVERIFICATION): $(VERIFICATION_OBJS)
$(LIBIMPACTSPH) $(LIBIMPACT) $(LIBVERIFICATION):
	@mkdir -p $(@D)
	@rm -f $@
	$(AR) $(AR_FLAGS) $@ $^
	$(RANLIB) $@

$(BINDIR)/impactsph: $(APP_OBJ) $(LIBIMPACT) $(LIBVERIFICATION) $(LIBIMPACTSPH)
	@mkdir -p $(@D)
	$(CXXLINKER) -o $@ $^ $(PETSC_LIB)

$(BINDIR)/impactsph-bench: $(BENCH_OBJ) $(LIBIMPACTSPH)
	@mkdir -p $(@D)
	$(CXXLINKER) -o $@ $^ $(PETSC_LIB)

# The model and the fits (no PETSc, no MPI)
$(OBJDIR)/model/%.o: $(SRCDIR)/model/%.cpp
	@mkdir -p $(@D)
	$(MODEL_CXX) -o $@ -c $(MODEL_CXXFLAGS) -I$(SRCDIR)/include -MMD -MP $<
$(OBJDIR)/model/%.o: $(SRCDIR)/model/%.c
	@mkdir -p $(@D)
	$(MODEL_CC) -o $@ -c $(MODEL_CFLAGS) -I$(SRCDIR)/include -MMD -MP $<
$(OBJDIR)/fit/%.o: $(SRCDIR)/fit/%.cpp
	@mkdir -p $(@D)
	$(MODEL_CXX) -o $@ -c $(MODEL_CXXFLAGS) -I$(SRCDIR)/include -I$(SRCDIR)/fit $(EIGEN_INCLUDE) -MMD -MP $<

$(LIBMODEL): $(MODEL_OBJ)
$(LIBFIT): $(FIT_OBJS)
$(LIBMODEL_FORTRAN): $(FMOD_OBJ)
$(LIBMODEL) $(LIBFIT) $(LIBMODEL_FORTRAN):
	@mkdir -p $(@D)
	@rm -f $@
	$(AR) $(AR_FLAGS) $@ $^
	$(RANLIB) $@

$(BINDIR)/impactsph-model: $(MODEL_CLI_OBJ) $(LIBMODEL)
	@mkdir -p $(@D)
	$(MODEL_CXX) -o $@ $^ -lm

$(BINDIR)/impactsph-fit: $(FIT_CLI_OBJ) $(LIBFIT) $(LIBMODEL)
	@mkdir -p $(@D)
	$(MODEL_CXX) -o $@ $^ -lm

# The Fortran module (ISO_C_BINDING) and its example
$(FMOD_OBJ): $(SRCDIR)/model/impactsph_model.f90
	@mkdir -p $(@D)
	$(MODEL_FC) -o $@ -c $(MODEL_FFLAGS) -J$(FMODDIR) $<
$(OBJDIR)/model/example_fortran.o: $(SRCDIR)/model/example_fortran.f90 $(FMOD_OBJ)
	@mkdir -p $(@D)
	$(MODEL_FC) -o $@ -c $(MODEL_FFLAGS) -I$(FMODDIR) $<
$(BINDIR)/impactsph-model-fortran: $(OBJDIR)/model/example_fortran.o $(LIBMODEL_FORTRAN) $(LIBMODEL)
	@mkdir -p $(@D)
	$(MODEL_FC) -o $@ $^ $(MODEL_CXX_RUNTIME)

# --------------------------------------------------------------------------- check
# Short checks of what was built (tens of seconds): the model at the paper's reference point
# against eq. (18) with Table 4, the Fortran example against it, a power law through
# impactsph-fit, the operator demo on a 2D lattice, and the first steps of the reference impact at
# D0/dx = 6 whose summary.json must record this build's code version.
CHECKDIR ?= $(OBJDIR)/check
MPIEXEC_FLAGS ?=
CHECK_MPIEXEC = $(MPIEXEC) -n 1 $(MPIEXEC_FLAGS)
check: all
	@rm -rf $(CHECKDIR) && mkdir -p $(CHECKDIR)
	@echo "check 1: impactsph-model at Table 3's reference point against eq. (18) with Table 4"
	@$(BINDIR)/impactsph-model -U 250 -D 25e-6 -mu 11 -rho 2665 -csv > $(CHECKDIR)/model.csv
	@awk -F, '$$1 == "D_star_end" { want = 0.807 * (250 / 241) ^ 0.238 * (25 / 24.7) ^ 0.072; d = $$2 / want - 1; \
	   printf "  D_star_end %s, eq. (18) %.10g\n", $$2, want; ok = (d < 1e-9 && d > -1e-9) } \
	   END { exit ok ? 0 : 1 }' $(CHECKDIR)/model.csv || { echo "FAIL: impactsph-model D_star_end"; exit 1; }
ifneq ($(FORTRAN),)
	@echo "check 2: the Fortran example prints the same D*_end (4 decimals)"
	@$(BINDIR)/impactsph-model-fortran > $(CHECKDIR)/fortran.txt
	@awk -F, 'NR == FNR { if ($$1 == "D_star_end") c = $$2; next } /D\*_end/ { split($$1, a, "="); f = a[2] + 0; \
	   printf "  Fortran D*_end %.4f, C %.10g\n", f, c; ok = (f - c < 5.001e-5 && c - f < 5.001e-5) } END { exit ok ? 0 : 1 }' \
	   $(CHECKDIR)/model.csv $(CHECKDIR)/fortran.txt || { echo "FAIL: Fortran example"; exit 1; }
else
	@echo "check 2: skipped (no Fortran compiler: MODEL_FC)"
endif
	@echo "check 3: impactsph-fit powerlaw recovers tau* = 16.7 theta^-0.391 (eq. 20)"
	@{ echo 'run[-],group[-],shape[-],cube_angles[deg],theta_i[deg],D0_over_dx[-],D_star_end[-],L_star_end[-],p_N_max[-],tau_max[-],roll_angle_end_deg[deg],tips[-]'; \
	   for th in 15 30 45 60 75; do awk -v th=$$th 'BEGIN { printf "s%d,sphere,sphere,0 0,%d,10,0.79,0.6,11.6,%.15g,5,0\n", th, th, 16.7 * th ^ -0.391 }'; done; } \
	   > $(CHECKDIR)/oblique.csv
	@$(BINDIR)/impactsph-fit powerlaw -csv $(CHECKDIR)/oblique.csv -out $(CHECKDIR)/fit > $(CHECKDIR)/fit.log 2>&1 \
	   || { cat $(CHECKDIR)/fit.log; echo "FAIL: impactsph-fit powerlaw"; exit 1; }
	@awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$$i] = i; next } $$c["group"] == "sphere" && $$c["quantity"] == "tau_max" { \
	   A = $$c["A"]; B = $$c["B"]; printf "  A %s B %s\n", A, B; ok = (A / 16.7 - 1) ^ 2 < 1e-18 && (B + 0.391) ^ 2 < 1e-18 } \
	   END { exit ok ? 0 : 1 }' $(CHECKDIR)/fit/powerlaw.csv || { echo "FAIL: impactsph-fit powerlaw A, B"; exit 1; }
	@grep -q '"name": "theta_min", "titles": \["theta_min\[deg\]", "theta_min"\], "datatype": "double", "schema:unitText": "deg"' \
	   $(CHECKDIR)/fit/powerlaw.csv-metadata.json || { echo "FAIL: impactsph-fit powerlaw: no units beside powerlaw.csv"; exit 1; }
	@echo "check 4: the operator demo on a 10 x 10 lattice (1 rank)"
	@$(CHECK_MPIEXEC) $(BINDIR)/impactsph -dim 2 -dx 0.1 -domain_upper 1,1 > $(CHECKDIR)/demo.txt 2>&1 \
	   || { cat $(CHECKDIR)/demo.txt; echo "FAIL: operator demo"; exit 1; }
	@grep -q '^particles 100 -$$' $(CHECKDIR)/demo.txt || { cat $(CHECKDIR)/demo.txt; echo "FAIL: operator demo: not 100 particles"; exit 1; }
	@awk '$$1 == "partition_of_unity_error" { print "  " $$0; ok = ($$2 + 0 < 1e-2) } END { exit ok ? 0 : 1 }' $(CHECKDIR)/demo.txt \
	   || { echo "FAIL: operator demo: partition of unity"; exit 1; }
	@echo "check 5: the reference impact at D0/dx = 6 to t* = 0.012 (3 steps); summary.json records the code version"
	@$(CHECK_MPIEXEC) $(BINDIR)/impactsph -options_file $(SRCDIR)/examples/sand-reference.opts -impact_resolution 6 \
	   -impact_t_star_end 0.012 -output_interval 0 -run_dir $(CHECKDIR)/impact > $(CHECKDIR)/impact.log 2>&1 \
	   || { tail -20 $(CHECKDIR)/impact.log; echo "FAIL: the impact run"; exit 1; }
	@v=`sed -n 's/^#define IMPACTSPH_VERSION "\(.*\)"$$/\1/p' $(VERSION_HEADER)`; \
	 grep -q "\"code_version\": *\"$$v\"" $(CHECKDIR)/impact/summary.json \
	   || { grep code_version $(CHECKDIR)/impact/summary.json; echo "FAIL: summary.json does not record code version $$v"; exit 1; }; \
	 echo "  code_version $$v"
	@test `grep -c . $(CHECKDIR)/impact/impact.csv` -ge 4 || { echo "FAIL: impact.csv has fewer than 3 samples after the header"; exit 1; }
	@echo "check: all passed"

# --------------------------------------------------------------------------- install
PREFIX ?= /usr/local
LIBDIR ?= lib
INCLUDEDIR ?= include
DATADIR ?= share
DEST = $(DESTDIR)$(PREFIX)
PETSC_VERSION_NUMBER = $(shell sed -n 's/^\#define PETSC_VERSION_\(MAJOR\|MINOR\|SUBMINOR\) *\([0-9]*\).*/\2/p' \
                         $(PETSC_DIR)/include/petscversion.h 2>/dev/null | paste -sd.)
PC_TO_PREFIX = $(shell echo "$(LIBDIR)/pkgconfig" | sed 's|[^/][^/]*|..|g')
PC_SED = -e 's|@IMPACTSPH_PC_TO_PREFIX@|$(PC_TO_PREFIX)|' -e 's|@CMAKE_INSTALL_LIBDIR@|$(LIBDIR)|' \
         -e 's|@CMAKE_INSTALL_INCLUDEDIR@|$(INCLUDEDIR)|' -e 's|@PROJECT_VERSION@|$(PROJECT_VERSION)|' \
         -e 's|@IMPACTSPH_PC_MODEL_LIBS@| $(MODEL_CXX_RUNTIME)|' -e 's|@IMPACTSPH_PC_MODEL_LIBS_PRIVATE@||' \
         -e 's|@IMPACTSPH_PC_PETSC_VERSION@|$(or $(PETSC_VERSION_NUMBER),3.18)|' \
         -e 's|@IMPACTSPH_PC_FORTRAN_MODDIR@|$(if $(FORTRAN),fmoddir=$${includedir}/impactsph/fortran)|'
install: all
	install -d $(DEST)/bin $(DEST)/$(LIBDIR)/pkgconfig $(DEST)/$(INCLUDEDIR)/impactsph/fit \
	  $(DEST)/$(DATADIR)/impactsph/examples/model $(DEST)/$(DATADIR)/doc/impactsph
	install -m 755 $(EXES) $(DEST)/bin
	install -m 644 $(LIBS) $(DEST)/$(LIBDIR)
	cd $(SRCDIR)/include && find impactsph \( -name '*.h' -o -name '*.hpp' \) -exec install -D -m 644 {} $(DEST)/$(INCLUDEDIR)/{} \;
	install -m 644 $(SRCDIR)/fit/fit.hpp $(SRCDIR)/fit/convergence.hpp $(DEST)/$(INCLUDEDIR)/impactsph/fit
ifneq ($(FORTRAN),)
	install -d $(DEST)/$(INCLUDEDIR)/impactsph/fortran
	install -m 644 $(FMODDIR)/impactsph_model.mod $(SRCDIR)/model/impactsph_model.f90 $(DEST)/$(INCLUDEDIR)/impactsph/fortran
endif
	for pc in impactsph-model impactsph; do sed $(PC_SED) $(SRCDIR)/cmake/$$pc.pc.in > $(DEST)/$(LIBDIR)/pkgconfig/$$pc.pc; done
	for pkg in impact verification; do sed $(PC_SED) -e "s|@IMPACTSPH_PC_PACKAGE@|$$pkg|g" $(SRCDIR)/cmake/impactsph-package.pc.in \
	  > $(DEST)/$(LIBDIR)/pkgconfig/impactsph-$$pkg.pc; done
	cp -R $(SRCDIR)/examples/. $(DEST)/$(DATADIR)/impactsph/examples
	install -m 644 $(SRCDIR)/model/example_fortran.f90 $(DEST)/$(DATADIR)/impactsph/examples/model
	rm -rf $(DEST)/$(DATADIR)/impactsph/scripts $(DEST)/$(DATADIR)/impactsph/python
	cp -R $(SRCDIR)/scripts $(DEST)/$(DATADIR)/impactsph/scripts
	cp -R $(SRCDIR)/python $(DEST)/$(DATADIR)/impactsph/python
	find $(DEST)/$(DATADIR)/impactsph \( -name __pycache__ -o -name '*.egg-info' \) -prune -exec rm -rf {} +
	for f in $(wildcard $(SRCDIR)/README.md $(SRCDIR)/LICENSE $(SRCDIR)/CITATION.cff $(SRCDIR)/docs/*.md); do \
	  install -m 644 $$f $(DEST)/$(DATADIR)/doc/impactsph; done
	@echo "installed into $(DEST) (pkg-config: $(DEST)/$(LIBDIR)/pkgconfig; the CMake package files come with the CMake build)"

# --------------------------------------------------------------------------- help
help:
	@sed -n '1,/^# help, clean/p' $(MAKEFILE_DIR)Makefile | sed 's/^# \{0,1\}//'

clean: clean-impactsph
clean-impactsph:
	rm -rf $(OBJDIR) $(BINDIR)

-include $(LIB_OBJS:.o=.d) $(IMPACT_OBJS:.o=.d) $(VERIFICATION_OBJS:.o=.d) $(APP_OBJ:.o=.d) $(BENCH_OBJ:.o=.d) $(MODEL_OBJ:.o=.d) $(MODEL_CLI_OBJ:.o=.d) \
         $(FIT_OBJS:.o=.d) $(FIT_CLI_OBJ:.o=.d)

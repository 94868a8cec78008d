# Makefile.am: softdrop library, command-line program, tests and benchmarks
ACLOCAL_AMFLAGS = -I m4
AM_CFLAGS = -Wall -Wextra $(SD_FP_CFLAGS) $(GSL_CFLAGS) $(FFTW_CFLAGS) $(SUITESPARSE_CFLAGS) $(OPENMP_CFLAGS)
# FFTW, UMFPACK, LAPACK and BLAS are not linked: dynload.c loads them on
# first use
DEP_LIBS = $(GSL_LIBS) $(OPENMP_CFLAGS) -lm
# the program and the tests link the library's objects themselves (the
# convenience library libsdcore: every internal name, no run-time search)
SD_LIBS = src/libsdcore.la $(DEP_LIBS)

# libsoftdrop: shared (versioned, SD_LT_VERSION in configure.ac) and
# static, made of libsdcore; softdrop.h is its public interface
lib_LTLIBRARIES = src/libsoftdrop.la
include_HEADERS = src/softdrop.h
src_libsoftdrop_la_SOURCES =
# only the names of softdrop.h are exported by the shared library
src_libsoftdrop_la_LDFLAGS = -version-info $(SD_LT_VERSION) $(OPENMP_CFLAGS) \
	-export-symbols-regex '^sd_(strerror|scene_set_default|scene_check|solve_scene|solve_scene_ws|workspace_alloc|workspace_free|solve_profile|free|sweep|set_threads|version)$$'
src_libsoftdrop_la_LIBADD = src/libsdcore.la $(DEP_LIBS)
noinst_LTLIBRARIES = src/libsdcore.la
src_libsdcore_la_SOURCES = src/rule.c src/kernel.c src/mesh.c src/system.c \
	src/solution.c src/angles.c src/energy.c src/scene.c src/driver.c \
	src/profile.c src/solve.c src/singular.c src/spectral.c src/volume.c src/ring.c src/hankel.c src/nonlinear.c src/sparse.c src/compress.c src/lens.c src/force.c src/memory.c src/layer.c src/layer_panel.c src/layer_ring.c \
	src/util.c src/dynload.c src/dense.c src/assemble.c src/solution_alloc.c src/result.c \
	src/internal.h src/dynload.h src/layer_table.h src/lapack.h src/util.h src/dense.h src/assemble.h src/compress.h

bin_PROGRAMS = src/softdrop
src_softdrop_SOURCES = src/cli/main.c src/cli/options.c src/cli/output.c src/cli/validate.c src/cli/bench.c src/cli/sweep.c src/cli/usage.c src/cli/profile_file.c \
	src/cli/cli.h
src_softdrop_CPPFLAGS = -I$(srcdir)/src
src_softdrop_CFLAGS = $(AM_CFLAGS) $(OPENMP_CFLAGS)
src_softdrop_LDADD = $(SD_LIBS) $(OPENMP_CFLAGS)

check_PROGRAMS = tests/example tests/test_public tests/test_library tests/test_stationary tests/test_estimate tests/test_soft tests/test_closed_form tests/test_hard tests/test_young tests/test_axi tests/test_nonlinear tests/test_sparse tests/test_compress tests/test_gaussian tests/test_kernel tests/test_spectral tests/test_energy tests/test_layer tests/test_layer_green tests/test_layer_panel tests/test_layer_real tests/test_layer_dirac tests/test_soft_layer tests/test_dynload tests/test_dynload_blas tests/fuzz_regress tests/strict_read
tests_test_soft_SOURCES = tests/test_soft.c tests/reference.c tests/soft_reference.c tests/quad_reference.c tests/reference.h tests/check.h
tests_test_soft_CPPFLAGS = -I$(srcdir)/src
tests_test_soft_LDADD = $(SD_LIBS) -lquadmath
tests_test_closed_form_SOURCES = tests/test_closed_form.c tests/reference.c tests/reference.h tests/check.h
tests_test_closed_form_CPPFLAGS = -I$(srcdir)/src
tests_test_closed_form_LDADD = $(SD_LIBS)
tests_test_gaussian_SOURCES = tests/test_gaussian.c tests/reference.c tests/reference.h tests/check.h
tests_test_gaussian_CPPFLAGS = -I$(srcdir)/src
tests_test_gaussian_LDADD = $(SD_LIBS)
tests_test_kernel_SOURCES = tests/test_kernel.c tests/check.h
tests_test_kernel_CPPFLAGS = -I$(srcdir)/src
tests_test_kernel_LDADD = $(SD_LIBS)
tests_test_spectral_SOURCES = tests/test_spectral.c tests/reference.c tests/reference.h tests/check.h
tests_test_spectral_CPPFLAGS = -I$(srcdir)/src
tests_test_spectral_LDADD = $(SD_LIBS)
tests_test_layer_SOURCES = tests/test_layer.c tests/check.h tests/layer_check.h
tests_test_layer_CPPFLAGS = -I$(srcdir)/src
tests_test_layer_LDADD = $(SD_LIBS)
tests_test_layer_green_SOURCES = tests/test_layer_green.c tests/check.h
tests_test_layer_green_CPPFLAGS = -I$(srcdir)/src
tests_test_layer_green_LDADD = $(SD_LIBS) $(FFTW_LIBS)
tests_test_layer_panel_SOURCES = tests/test_layer_panel.c tests/check.h
tests_test_layer_panel_CPPFLAGS = -I$(srcdir)/src
tests_test_layer_panel_LDADD = $(SD_LIBS)
tests_test_layer_real_SOURCES = tests/test_layer_real.c tests/check.h tests/layer_check.h
tests_test_layer_real_CPPFLAGS = -I$(srcdir)/src
tests_test_layer_real_LDADD = $(SD_LIBS)
tests_test_soft_layer_SOURCES = tests/test_soft_layer.c tests/check.h tests/layer_check.h
tests_test_soft_layer_CPPFLAGS = -I$(srcdir)/src
tests_test_soft_layer_LDADD = $(SD_LIBS)
tests_test_layer_dirac_SOURCES = tests/test_layer_dirac.c tests/check.h tests/layer_check.h
tests_test_layer_dirac_CPPFLAGS = -I$(srcdir)/src
tests_test_layer_dirac_LDADD = $(SD_LIBS)
# dynload.c compiled into the test with sonames that do not exist
tests_test_dynload_SOURCES = tests/test_dynload.c tests/check.h
tests_test_dynload_CPPFLAGS = -I$(srcdir)/src
tests_test_dynload_LDADD = $(SD_LIBS) -lpthread
tests_test_dynload_blas_SOURCES = tests/test_dynload_blas.c tests/check.h
tests_test_dynload_blas_CPPFLAGS = -I$(srcdir)/src
tests_test_dynload_blas_LDADD = $(SD_LIBS) -lpthread
tests_test_energy_SOURCES = tests/test_energy.c tests/reference.c tests/reference.h tests/check.h
tests_test_energy_CPPFLAGS = -I$(srcdir)/src
tests_test_energy_LDADD = $(SD_LIBS)
tests_test_compress_SOURCES = tests/test_compress.c tests/reference.c tests/reference.h tests/check.h
tests_test_compress_CPPFLAGS = -I$(srcdir)/src -I$(srcdir)/tests
tests_test_compress_LDADD = $(SD_LIBS)
tests_test_sparse_SOURCES = tests/test_sparse.c tests/check.h
tests_test_sparse_CPPFLAGS = -I$(srcdir)/src
tests_test_sparse_LDADD = $(SD_LIBS)
tests_test_nonlinear_SOURCES = tests/test_nonlinear.c tests/check.h
tests_test_nonlinear_CPPFLAGS = -I$(srcdir)/src
tests_test_nonlinear_LDADD = $(SD_LIBS)
tests_test_axi_SOURCES = tests/test_axi.c tests/check.h
tests_test_axi_CPPFLAGS = -I$(srcdir)/src
tests_test_axi_LDADD = $(SD_LIBS)
tests_test_young_SOURCES = tests/test_young.c tests/check.h
tests_test_young_CPPFLAGS = -I$(srcdir)/src
tests_test_young_LDADD = $(SD_LIBS)
tests_test_hard_SOURCES = tests/test_hard.c tests/reference.c tests/soft_reference.c tests/reference.h tests/check.h
tests_test_hard_CPPFLAGS = -I$(srcdir)/src
tests_test_hard_LDADD = $(SD_LIBS)
tests_test_stationary_SOURCES = tests/test_stationary.c tests/check.h
tests_test_stationary_CPPFLAGS = -I$(srcdir)/src
tests_test_stationary_LDADD = $(SD_LIBS)
tests_test_estimate_SOURCES = tests/test_estimate.c tests/reference.c tests/reference.h tests/check.h
tests_test_estimate_CPPFLAGS = -I$(srcdir)/src
tests_test_estimate_LDADD = $(SD_LIBS)
tests_test_library_SOURCES = tests/test_library.c tests/check.h
tests_test_library_CPPFLAGS = -I$(srcdir)/src
tests_test_library_LDADD = $(SD_LIBS)
# the public interface alone, through the shared library
tests_test_public_SOURCES = tests/test_public.c tests/check.h
tests_test_public_CPPFLAGS = -I$(srcdir)/src
tests_test_public_LDADD = src/libsoftdrop.la $(GSL_LIBS) -lpthread -lm
tests_example_SOURCES = tests/example.c
tests_example_CPPFLAGS = -I$(srcdir)/src
tests_example_LDADD = $(SD_LIBS)
tests_strict_read_SOURCES = tests/strict_read.c
tests_strict_read_LDADD = -lm
tests_fuzz_regress_SOURCES = tests/fuzz_parsers.c src/cli/options.c src/cli/usage.c src/cli/profile_file.c src/cli/output.c src/cli/cli.h
tests_fuzz_regress_CPPFLAGS = -I$(srcdir)/src -I$(srcdir)/src/cli -DFUZZ_REGRESSION_MAIN
tests_fuzz_regress_LDADD = $(SD_LIBS)

TESTS = tests/example tests/test_public tests/test_library tests/test_kernel tests/test_soft tests/test_closed_form tests/test_gaussian tests/test_spectral tests/test_layer tests/test_layer_green tests/test_layer_panel tests/test_layer_real tests/test_layer_dirac tests/test_soft_layer tests/test_energy tests/test_stationary tests/test_estimate tests/test_hard tests/test_young tests/test_axi tests/test_nonlinear tests/test_sparse tests/test_compress tests/test_dynload tests/test_dynload_blas tests/test_fuzz_corpus.sh tests/test_cli.sh tests/test_output.sh tests/test_pkgconfig.sh tests/test_python.sh tests/test_docs.sh
TESTS_ENVIRONMENT = top_builddir=$(top_builddir); PYTHON='$(PYTHON)'; PACKAGE_VERSION='$(PACKAGE_VERSION)'; export PYTHON PACKAGE_VERSION; top_srcdir=$(top_srcdir); CC='$(CC)'; CFLAGS='$(CFLAGS)'; LDFLAGS='$(LDFLAGS)'; PKG_CONFIG='$(PKG_CONFIG)'; export top_builddir top_srcdir CC CFLAGS LDFLAGS PKG_CONFIG; SOFTDROP=$(abs_top_builddir)/src/softdrop; export SOFTDROP; FUZZ_REGRESS=$(abs_top_builddir)/tests/fuzz_regress; export FUZZ_REGRESS; STRICT_READ=$(abs_top_builddir)/tests/strict_read; export STRICT_READ;
EXTRA_DIST = bootstrap README.md doc/design.md doc/model.md doc/interface.md tests/test_docs.sh python/softdrop/__init__.py.in tests/test_python.sh tests/test_python.py tests/test_pkgconfig.sh softdrop-uninstalled.pc.in tests/test_cli.sh tests/test_output.sh tests/test_fuzz_corpus.sh tests/fuzz_corpus data/fig2.scene data/fig3.scene data/fig4a.scene data/fig4b.scene data/films.scene data/young.scene data/figures.sh data/figures.gp m4/.keep .ci/run man/gen.sh softdrop.pc.in bench/accuracy.c bench/speed.c bench/sparsity.c bench/coverage.c bench/fftbase.c bench/fft.sh bench/layer.c bench/layer_real.c bench/single.c bench/sweep.sh bench/speed.gp

# the Python module softdrop (ctypes over libsoftdrop.so): the installed
# libdir written into it, so that it finds the library it came with
python/softdrop/__init__.py: $(srcdir)/python/softdrop/__init__.py.in Makefile
	@$(MKDIR_P) python/softdrop
	$(AM_V_GEN)sed -e 's|@libdir[@]|$(libdir)|g' $(srcdir)/python/softdrop/__init__.py.in > $@
if HAVE_PYTHON
nodist_pkgpython_PYTHON = python/softdrop/__init__.py
endif
noinst_DATA = python/softdrop/__init__.py
CLEANFILES_PY = python/softdrop/__init__.py

# make installcheck (and distcheck): the installed softdrop.pc links the
# example against the installed library, and the installed Python module
# finds that library by itself
installcheck-local:
	PKG_CONFIG_PATH=$(DESTDIR)$(pkgconfigdir) $(CC) $(CFLAGS) \
	  `PKG_CONFIG_PATH=$(DESTDIR)$(pkgconfigdir) $(PKG_CONFIG) --cflags softdrop` \
	  $(srcdir)/tests/example.c $(LDFLAGS) \
	  `PKG_CONFIG_PATH=$(DESTDIR)$(pkgconfigdir) $(PKG_CONFIG) --libs softdrop` -o installcheck-example$(EXEEXT)
	LD_LIBRARY_PATH=$(DESTDIR)$(libdir) ./installcheck-example$(EXEEXT)
	rm -f installcheck-example$(EXEEXT)
if HAVE_PYTHON
	if test -z "$(DESTDIR)" && $(PYTHON) -c 'import numpy' 2>/dev/null; then \
	  cd / && env -u SOFTDROP_LIBRARY PYTHONPATH=$(DESTDIR)$(pythondir) $(PYTHON) -B -c \
	    "import softdrop, sys; r = softdrop.solve(softness=1e-3); print('installed module:', softdrop.__file__, softdrop.version(), r['theta']); sys.exit(not 89.5 < r['theta'] < 90)"; \
	else echo "installcheck: no numpy (or DESTDIR set): the Python module not tried"; fi
endif

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = softdrop.pc

# the man page, generated from --help (man/gen.sh)
man_MANS = softdrop.1
softdrop.1: src/softdrop$(EXEEXT) $(srcdir)/man/gen.sh
	$(SHELL) $(srcdir)/man/gen.sh ./src/softdrop$(EXEEXT) $(PACKAGE_VERSION) > $@

# speed against error (README): make bench writes bench/accuracy.tsv,
# bench/fft.tsv (bench/fft.sh: softdrop's FFT against bench/fftbase) and
# bench/single.tsv (one scene, whole process against whole process) and
# bench/sweep.tsv (the sweep of Fig. 3, whole process, scenes per second)
EXTRA_PROGRAMS = bench/accuracy bench/speed bench/sparsity bench/coverage bench/fftbase bench/single bench/layer bench/layer_real tools/gen_layer_green
# the generator of src/layer_table.h (make tools/gen_layer_green): the
# table is in the tree, the generator kept to remake and check it
tools_gen_layer_green_SOURCES = tools/gen_layer_green.c
tools_gen_layer_green_LDADD = -lm
bench_single_SOURCES = bench/single.c tests/reference.c tests/reference.h
bench_single_CPPFLAGS = -I$(srcdir)/tests
bench_single_LDADD = $(GSL_LIBS) -lm
# the yardstick of the Fourier reference: FFTW directly, none of spectral.c
bench_fftbase_SOURCES = bench/fftbase.c tests/reference.c tests/reference.h
bench_fftbase_CPPFLAGS = -I$(srcdir)/tests
bench_fftbase_LDADD = $(DEP_LIBS) $(LAPACK_LIBS) $(BLAS_LIBS) $(FFTW_LIBS)
bench_coverage_SOURCES = bench/coverage.c tests/reference.c tests/soft_reference.c tests/reference.h
bench_coverage_CPPFLAGS = -I$(srcdir)/src -I$(srcdir)/tests
bench_coverage_LDADD = $(SD_LIBS)
bench_speed_SOURCES = bench/speed.c tests/reference.c tests/reference.h
bench_speed_CPPFLAGS = -I$(srcdir)/src -I$(srcdir)/tests
bench_speed_LDADD = $(SD_LIBS)
bench_layer_SOURCES = bench/layer.c
bench_layer_CPPFLAGS = -I$(srcdir)/src
bench_layer_LDADD = $(SD_LIBS)
bench_layer_real_SOURCES = bench/layer_real.c
bench_layer_real_CPPFLAGS = -I$(srcdir)/src
bench_layer_real_LDADD = $(SD_LIBS)
bench_sparsity_SOURCES = bench/sparsity.c
bench_sparsity_CPPFLAGS = -I$(srcdir)/src
bench_sparsity_LDADD = $(SD_LIBS) $(LAPACK_LIBS) $(BLAS_LIBS)
bench_accuracy_SOURCES = bench/accuracy.c tests/reference.c tests/reference.h
bench_accuracy_CPPFLAGS = -I$(srcdir)/src -I$(srcdir)/tests
bench_accuracy_LDADD = $(SD_LIBS)
CLEANFILES = $(EXTRA_PROGRAMS) softdrop.1 $(CLEANFILES_PY)

bench: src/softdrop$(EXEEXT) bench/accuracy$(EXEEXT) bench/speed$(EXEEXT) bench/sparsity$(EXEEXT) bench/coverage$(EXEEXT) bench/fftbase$(EXEEXT) bench/single$(EXEEXT) bench/layer$(EXEEXT) bench/layer_real$(EXEEXT)
	@mkdir -p bench
	./bench/single$(EXEEXT) ./src/softdrop$(EXEEXT) ./bench/fftbase$(EXEEXT) | tee bench/single.tsv
	$(SHELL) $(srcdir)/bench/sweep.sh ./src/softdrop$(EXEEXT) 3 | tee bench/sweep.tsv
	./bench/coverage$(EXEEXT) | tee bench/coverage.tsv
	./bench/coverage$(EXEEXT) --layer | tee bench/coverage_layer.tsv
	./bench/accuracy$(EXEEXT) | tee bench/accuracy.tsv
	./bench/speed$(EXEEXT) | tee bench/speed.tsv
	./bench/speed$(EXEEXT) --gibbs | tee bench/gibbs.tsv
	./bench/sparsity$(EXEEXT) | tee bench/sparsity.tsv
	$(SHELL) $(srcdir)/bench/fft.sh ./src/softdrop$(EXEEXT) ./bench/fftbase$(EXEEXT) | tee bench/fft.tsv
	./bench/layer$(EXEEXT) | tee bench/layer.tsv
	./bench/layer_real$(EXEEXT) | tee bench/layer_real.tsv
	if command -v gnuplot >/dev/null; then gnuplot -e "tsv='bench/speed.tsv'; out='bench/speed.png'" $(srcdir)/bench/speed.gp; else echo "gnuplot not installed: no plot"; fi

figures: src/softdrop$(EXEEXT)
	$(SHELL) $(srcdir)/data/figures.sh $(abs_top_builddir)/src/softdrop $(srcdir)/data figures
.PHONY: figures

bench-quick: bench/accuracy$(EXEEXT)
	./bench/accuracy$(EXEEXT) --quick
.PHONY: bench bench-quick

# liverheo: one non-recursive build. The library holds everything; programs are thin mains.
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_builddir) -DDATADIR_DEFAULT='"$(pkgdatadir)/paper"' -DTARGETS_DEFAULT='"$(pkgdatadir)/params/targets.tsv"' $(GSL_CFLAGS) $(NLOPT_CFLAGS) $(HDF5_CFLAGS) $(QHULL_CFLAGS) $(INIH_CFLAGS)
AM_CFLAGS = -std=c11 -D_DEFAULT_SOURCE -fno-math-errno -Wall -Wextra -Wshadow -Wno-unused-parameter \
	-Werror=implicit-function-declaration -Werror=int-conversion $(SANITIZER_FLAGS)
AM_LDFLAGS = $(SANITIZER_FLAGS)
LDADD = src/libliverheo.a $(NLOPT_LIBS) $(HDF5_LIBS) $(QHULL_LIBS) $(INIH_LIBS) $(GSL_LIBS) -lm

noinst_LIBRARIES = src/libliverheo.a
src_libliverheo_a_SOURCES = \
	src/base/error.c src/base/error.h src/base/clock.h src/base/grow.h src/base/heap.h src/base/vec2.h \
	src/stats/describe.c src/stats/describe.h \
	src/stats/ttest.c src/stats/ttest.h \
	src/stats/regress.c src/stats/regress.h \
	src/stats/anova.c src/stats/anova.h \
	src/stats/fraction.c src/stats/fraction.h \
	src/stats/pool.c src/stats/pool.h \
	src/stats/adjust.c src/stats/adjust.h \
	src/stats/bootstrap.c src/stats/bootstrap.h \
	src/stats/roundoff.c src/stats/roundoff.h \
	src/io/table.c src/io/table.h \
	src/io/columns.c src/io/columns.h \
	src/io/format.c src/io/format.h \
	src/io/atomic.c src/io/atomic.h \
	src/io/inivalue.c src/io/inivalue.h \
	src/runio/paramfile.c src/runio/paramfile.h \
	src/runio/runfile.c src/runio/runfile.h \
	src/runio/runread.c src/runio/runread.h src/runio/h5setup.h \
	src/runio/runrecord.c src/runio/runrecord.h \
	src/mesh/mesh.c src/mesh/mesh.h \
	src/mesh/meshcheck.c src/mesh/meshcheck.h \
	src/mesh/voronoi.c src/mesh/voronoi.h \
	src/mesh/topo.c src/mesh/topo.h \
	src/mesh/pattern.c src/mesh/pattern.h \
	src/model/params.c src/model/params.h \
	src/model/forces.c src/model/forces.h \
	src/model/contact.c src/model/contact.h \
	src/model/outline.c src/model/outline.h \
	src/model/dissipation.c src/model/dissipation.h \
	src/model/implicit.c src/model/implicit.h \
	src/model/sim.c src/model/sim.h \
	src/model/guard.c src/model/guard.h \
	src/model/remodel.c src/model/remodel.h \
	src/model/stiffness.c src/model/stiffness.h \
	src/model/runloop.c src/model/runloop.h \
	src/kin/tensor.c src/kin/tensor.h \
	src/kin/kinematics.c src/kin/kinematics.h \
	src/kin/fields.c src/kin/fields.h \
	src/kin/analysis.c src/kin/analysis.h \
	src/kin/tracks.c src/kin/tracks.h \
	src/kin/tracked.c src/kin/tracked.h \
	src/fit/ringlaw.c src/fit/ringlaw.h \
	src/fit/nls.c src/fit/nls.h \
	src/fit/ringfit.c src/fit/ringfit.h \
	src/fit/ringdata.c src/fit/ringdata.h \
	src/fit/synth.c src/fit/synth.h \
	src/report/paperstats.c src/report/paperstats.h \
	src/report/plot.c src/report/plot.h \
	src/report/sweepreport.c src/report/sweepreport.h \
	src/report/external.c src/report/external.h \
	src/report/comparison.c src/report/comparison.h \
	src/report/trend.c src/report/trend.h \
	src/report/trendslopes.c src/report/trendslopes.h \
	src/report/targets.c src/report/targets.h \
	src/report/groups.c src/report/groups.h \
	src/report/snapshot.c src/report/snapshot.h \
	src/report/latex.c src/report/latex.h \
	src/report/document.c src/report/document.h \
	src/report/rings.c src/report/rings.h \
	src/report/mutantreport.c src/report/mutantreport.h \
	src/pipeline/mutantfile.c src/pipeline/mutantfile.h \
	src/pipeline/pipeline.c src/pipeline/pipeline.h \
	src/calib/calibfile.c src/calib/calibfile.h \
	src/calib/calibrate.c src/calib/calibrate.h \
	src/sweep/sweepfile.c src/sweep/sweepfile.h \
	src/sweep/sweeprun.c src/sweep/sweeprun.h \
	src/sweep/sweeplocal.c src/sweep/sweeplocal.h \
	src/sweep/sweeptable.c src/sweep/sweeptable.h \
	src/cli/common.c src/cli/common.h

bin_PROGRAMS = src/rheo-stats src/rheo-report src/rheo-fit src/rheo-sim src/rheo-kin src/rheo-sweep src/rheo-pipeline \
	src/rheo-calibrate
src_rheo_stats_SOURCES = src/cli/rheo-stats.c
src_rheo_report_SOURCES = src/cli/rheo-report.c
src_rheo_fit_SOURCES = src/cli/rheo-fit.c
src_rheo_sim_SOURCES = src/cli/rheo-sim.c
src_rheo_kin_SOURCES = src/cli/rheo-kin.c
src_rheo_sweep_SOURCES = src/cli/rheo-sweep.c
src_rheo_pipeline_SOURCES = src/cli/rheo-pipeline.c
src_rheo_calibrate_SOURCES = src/cli/rheo-calibrate.c
src_rheo_sweep_CPPFLAGS = $(AM_CPPFLAGS) $(MPI_CFLAGS)
src_rheo_sweep_LDADD = $(LDADD) $(MPI_LIBS)

dist_man_MANS = src/cli/rheo-stats.1 src/cli/rheo-report.1 src/cli/rheo-fit.1 src/cli/rheo-sim.1 src/cli/rheo-kin.1 src/cli/rheo-sweep.1 src/cli/rheo-pipeline.1 src/cli/rheo-calibrate.1

# --- tests: C unit tests and shell program tests, all printing TAP --------------------------
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/tap-driver.sh
TEST_EXTENSIONS = .sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = top_srcdir='$(top_srcdir)' top_builddir='$(top_builddir)' MPIRUN='$(MPIRUN)'; export top_srcdir top_builddir MPIRUN;
if USE_VALGRIND
LOG_COMPILER = $(VALGRIND) --quiet --error-exitcode=99 --leak-check=full
endif

unit_tests = tests/test-describe tests/test-ttest tests/test-anova tests/test-fraction \
	tests/test-pool tests/test-adjust tests/test-bootstrap tests/test-table tests/test-roundoff \
	tests/test-ringlaw tests/test-ringfit tests/test-mesh tests/test-model \
	tests/test-kinematics tests/test-vec2 tests/test-runrecord tests/test-sweepfile tests/test-sweeprun tests/test-error tests/test-fields tests/test-forces tests/test-stiffness tests/test-contact tests/test-outline \
	tests/test-pattern tests/test-nls tests/test-paramfile tests/test-guard tests/test-tracks tests/test-remodel tests/test-runfile \
	tests/test-analysis tests/test-implicit tests/test-regress
check_PROGRAMS = $(unit_tests) tests/bench-bootstrap tests/bench-sim
program_tests = tests/rheo-stats.sh tests/rheo-stats-errors.sh tests/paper-stats.sh tests/rheo-fit.sh tests/rheo-sim.sh tests/rheo-kin.sh tests/rheo-sweep.sh tests/rheo-pipeline.sh tests/rheo-calibrate.sh tests/rheo-report-targets.sh tests/readme.sh
TESTS = $(unit_tests) $(program_tests)
noinst_HEADERS = tests/tap.h tests/meshes.h tests/simtest.h tests/gradient.h tests/textfile.h
dist_doc_DATA = README.md src/DESIGN.md src/runio/runfile-schema.md
EXTRA_DIST = autogen.sh $(program_tests) tests/lib.sh tests/bench-sweep.sh tests/data .ci data reports/README.md reports/reproduce.sh

tests_test_describe_SOURCES = tests/test-describe.c
tests_test_ttest_SOURCES = tests/test-ttest.c
tests_test_regress_SOURCES = tests/test-regress.c
tests_test_anova_SOURCES = tests/test-anova.c
tests_test_fraction_SOURCES = tests/test-fraction.c
tests_test_pool_SOURCES = tests/test-pool.c
tests_test_adjust_SOURCES = tests/test-adjust.c
tests_test_bootstrap_SOURCES = tests/test-bootstrap.c
tests_test_table_SOURCES = tests/test-table.c
tests_test_roundoff_SOURCES = tests/test-roundoff.c
tests_test_ringlaw_SOURCES = tests/test-ringlaw.c
tests_test_ringfit_SOURCES = tests/test-ringfit.c
tests_test_mesh_SOURCES = tests/test-mesh.c
tests_test_model_SOURCES = tests/test-model.c
tests_test_kinematics_SOURCES = tests/test-kinematics.c
tests_test_vec2_SOURCES = tests/test-vec2.c
tests_test_runrecord_SOURCES = tests/test-runrecord.c
tests_test_sweepfile_SOURCES = tests/test-sweepfile.c
tests_test_sweeprun_SOURCES = tests/test-sweeprun.c
tests_test_error_SOURCES = tests/test-error.c
tests_test_fields_SOURCES = tests/test-fields.c
tests_test_forces_SOURCES = tests/test-forces.c
tests_test_implicit_SOURCES = tests/test-implicit.c
tests_test_stiffness_SOURCES = tests/test-stiffness.c
tests_test_contact_SOURCES = tests/test-contact.c
tests_test_outline_SOURCES = tests/test-outline.c
tests_test_pattern_SOURCES = tests/test-pattern.c
tests_test_nls_SOURCES = tests/test-nls.c
tests_test_paramfile_SOURCES = tests/test-paramfile.c
tests_test_guard_SOURCES = tests/test-guard.c
tests_test_tracks_SOURCES = tests/test-tracks.c
tests_test_remodel_SOURCES = tests/test-remodel.c
tests_test_runfile_SOURCES = tests/test-runfile.c
tests_test_analysis_SOURCES = tests/test-analysis.c
tests_bench_bootstrap_SOURCES = tests/bench-bootstrap.c
tests_bench_sim_SOURCES = tests/bench-sim.c

# --- the paper's statistics, recomputed from data/paper -------------------------------------
reproduce_programs = src/rheo-report src/rheo-sim src/rheo-kin src/rheo-sweep src/rheo-pipeline
reproduce: $(reproduce_programs)
	$(SHELL) $(top_srcdir)/reports/reproduce.sh src $(top_srcdir) reports/out
reproduce-quick: $(reproduce_programs)
	$(SHELL) $(top_srcdir)/reports/reproduce.sh src $(top_srcdir) reports/out-quick quick

bench: tests/bench-bootstrap tests/bench-sim src/rheo-sweep src/rheo-sim src/rheo-kin
	tests/bench-bootstrap
	tests/bench-sim
	top_srcdir='$(top_srcdir)' top_builddir='$(top_builddir)' MPIRUN='$(MPIRUN)' $(SHELL) $(top_srcdir)/tests/bench-sweep.sh

.PHONY: reproduce reproduce-quick bench
clean-local:
	rm -rf reports/out reports/out-quick

paperdatadir = $(pkgdatadir)/paper
dist_paperdata_DATA = data/paper/groups.tsv data/paper/pooled.tsv data/paper/tests.tsv \
	data/paper/fractions.tsv data/paper/fits.tsv data/paper/geometry.tsv data/paper/README.md
examplesdir = $(pkgdatadir)/examples
dist_examples_DATA = data/examples/tracked-cells.csv data/examples/tracked-links.csv data/examples/wt-summary.tsv data/examples/README.md
mutantexampledir = $(pkgdatadir)/examples/mutant
dist_mutantexample_DATA = data/examples/mutant/ShX.ini data/examples/mutant/rings.csv data/examples/mutant/doubles.csv data/examples/mutant/make-example.sh
paramsdir = $(pkgdatadir)/params
dist_params_DATA = data/params/default.ini data/params/wt.ini data/params/dry.ini \
	data/params/shiia.ini data/params/shiib.ini data/params/targets.tsv
calibrationdir = $(pkgdatadir)/calibration
dist_calibration_DATA = data/calibration/wt.ini
sweepsdir = $(pkgdatadir)/sweeps
dist_sweeps_DATA = data/sweeps/smoke.ini data/sweeps/wt.ini data/sweeps/dry.ini data/sweeps/shiia.ini \
	data/sweeps/shiib.ini data/sweeps/rings-wt.ini data/sweeps/rings-shiia.ini data/sweeps/rings-shiib.ini \
	data/sweeps/trend-eta.ini data/sweeps/trend-eta-paper.ini data/sweeps/trend-p0-dry.ini data/sweeps/trend-p0.ini \
	data/sweeps/trend-activity.ini data/sweeps/trend-activity-paper.ini data/sweeps/trend-onset.ini \
	data/sweeps/trend-neck.ini \
	data/sweeps/slurm-array.sh

#!/usr/bin/perl
# A compiler and linker launcher (CMAKE_CXX_COMPILER_LAUNCHER,
# CMAKE_CXX_LINKER_LAUNCHER) that runs the command once one of
# $TRIPODYN_JOB_SLOTS slots (default 1) is free, the slots being lock files
# in $TRIPODYN_JOB_SLOTS_DIR shared by every build that uses it
# (scripts/ci-build-and-test.sh sets both: a slot a core). CI runs the
# Release and the sanitized build at once, each ninja with -j $(nproc):
# without the slots that is twice as many compilers as cores, and a compile
# of the gait's library then takes 97 s of CPU instead of 74 (g++ processes
# of a few GB evict each other's caches). The command inherits the locked
# file, so the slot is free again when it exits. Without
# $TRIPODYN_JOB_SLOTS_DIR it runs the command at once.
#   TRIPODYN_JOB_SLOTS_DIR=<dir> [TRIPODYN_JOB_SLOTS=<n>] scripts/job-slots.pl <command...>
use strict;
use warnings;
use Fcntl qw(:flock F_GETFD F_SETFD FD_CLOEXEC);

my $dir = $ENV{TRIPODYN_JOB_SLOTS_DIR} // '';
my $held;  # the locked slot's file: open until the command exits
if ($dir ne '') {
  my $slots = $ENV{TRIPODYN_JOB_SLOTS} || 1;
  until ($held) {
    for my $i (0 .. $slots - 1) {
      open(my $fh, '>>', "$dir/slot$i") or die "job-slots: $dir/slot$i: $!\n";
      if (flock($fh, LOCK_EX | LOCK_NB)) { $held = $fh; last; }
      close($fh);
    }
    select(undef, undef, undef, 0.05) unless $held;  # 50 ms, in this process
  }
  # keep the locked file open across exec
  my $flags = fcntl($held, F_GETFD, 0) or die "job-slots: fcntl: $!\n";
  fcntl($held, F_SETFD, $flags & ~FD_CLOEXEC) or die "job-slots: fcntl: $!\n";
}
exec { $ARGV[0] } @ARGV or die "job-slots: $ARGV[0]: $!\n";

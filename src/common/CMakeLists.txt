slipstream_library(common
  SOURCES csv.cc text_file.cc stable_hash.cc base64.cc quoted.cc
  DEPS fmt::fmt)

slipstream_test(csv_test SOURCES csv_test.cc DEPS slipstream_common)
slipstream_test(text_file_test SOURCES text_file_test.cc DEPS slipstream_common)
slipstream_test(stable_hash_test SOURCES stable_hash_test.cc DEPS slipstream_common)
slipstream_test(check_test SOURCES check_test.cc DEPS slipstream_common)
slipstream_test(quoted_test SOURCES quoted_test.cc DEPS slipstream_common)
slipstream_test(base64_test SOURCES base64_test.cc DEPS slipstream_common)

// Keeps the test-support library non-empty before any helper source exists.
namespace cbfstl::test {
int support_library_anchor = 0;
}  // namespace cbfstl::test

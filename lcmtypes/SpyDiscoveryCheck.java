// Checks that lcm-spy would decode every aloft type: lcm-spy's own type database
// (lcm.spy.LCMTypeDatabase, which scans the jars on CLASSPATH) must map each type's fingerprint
// to that type. Run by check_jar.cmake in Java's single-file source mode:
//   CLASSPATH=aloft-lcmtypes.jar java -cp lcm.jar SpyDiscoveryCheck.java <jar> <type>...
import java.io.File;
import java.net.URL;
import java.net.URLClassLoader;

public class SpyDiscoveryCheck {
  public static void main(String[] args) throws Exception {
    if (args.length < 2) {
      System.err.println("usage: SpyDiscoveryCheck <aloft-lcmtypes.jar> <type_name>...");
      System.exit(2);
    }
    URL[] jar = {new File(args[0]).toURI().toURL()};
    lcm.spy.LCMTypeDatabase database = new lcm.spy.LCMTypeDatabase();
    int failures = 0;
    ClassLoader parent = SpyDiscoveryCheck.class.getClassLoader();
    try (URLClassLoader loader = new URLClassLoader(jar, parent)) {
      for (int i = 1; i < args.length; ++i) {
        String name = "aloft." + args[i];
        long fingerprint = loader.loadClass(name).getField("LCM_FINGERPRINT").getLong(null);
        Class<?> found = database.getClassByFingerprint(fingerprint);
        if (found == null || !found.getName().equals(name)) {
          System.err.printf("%s: fingerprint 0x%016x not known to lcm-spy's type database%n",
                            name, fingerprint);
          ++failures;
        } else {
          System.out.printf("%s: fingerprint 0x%016x%n", name, fingerprint);
        }
      }
    }
    System.exit(failures == 0 ? 0 : 1);
  }
}

// A Java agent that lets a test read what the real lcm-spy shows, without changing lcm-spy or the
// command that starts it (ctest lcm_spy_live, check_spy.sh):
//   JAVA_TOOL_OPTIONS=-javaagent:spy-probe.jar=OUT tools/aloft spy --no-build --lcm-url URL
// Twice a second, on Swing's event thread, it finds lcm-spy's channel table (the JTable whose
// columns include "Channel", "Type" and "Num Msgs") in the open windows and writes its rows to
// OUT (written whole to OUT.tmp, then renamed over OUT), one a line, tab-separated:
//   channel <name> <type as shown, e.g. mission_t, or "?? <fingerprint>"> <messages received>
// The first line is "windows <count of visible frames> <title of the table's frame>". The thread
// is a daemon: it never keeps lcm-spy running, and it stops nothing.
import java.awt.Component;
import java.awt.Container;
import java.awt.Frame;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;
import javax.swing.JTable;
import javax.swing.SwingUtilities;
import javax.swing.table.TableModel;

public final class SpyProbe {
  private SpyProbe() {}

  public static void premain(String args) {
    if (args == null || args.isEmpty()) {
      System.err.println("SpyProbe: give the output file: -javaagent:spy-probe.jar=OUT");
      return;
    }
    Path out = Paths.get(args);
    Thread thread = new Thread(() -> run(out), "aloft-spy-probe");
    thread.setDaemon(true);
    thread.start();
  }

  private static void run(Path out) {
    Path tmp = out.resolveSibling(out.getFileName() + ".tmp");
    while (true) {
      try {
        Thread.sleep(500);
        // Frame.getFrames() before touching Swing: the probe does not start AWT on its own.
        if (Frame.getFrames().length == 0) continue;
        String[] text = new String[1];
        SwingUtilities.invokeAndWait(() -> text[0] = snapshot());
        if (text[0] == null) continue;
        Files.write(tmp, text[0].getBytes(StandardCharsets.UTF_8));
        Files.move(tmp, out, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
      } catch (InterruptedException e) {
        return;
      } catch (IOException | java.lang.reflect.InvocationTargetException e) {
        System.err.println("SpyProbe: " + e);
      }
    }
  }

  // On the event thread: the channel table's rows, or null while there is no such table.
  private static String snapshot() {
    int visible = 0;
    for (Frame frame : Frame.getFrames()) {
      if (frame.isVisible()) ++visible;
    }
    for (Frame frame : Frame.getFrames()) {
      JTable table = findChannelTable(frame);
      if (table == null) continue;
      TableModel model = table.getModel();
      int channel = column(model, "Channel");
      int type = column(model, "Type");
      int count = column(model, "Num Msgs");
      StringBuilder text = new StringBuilder();
      text.append("windows\t").append(visible).append('\t').append(frame.getTitle()).append('\n');
      for (int row = 0; row < model.getRowCount(); ++row) {
        text.append("channel\t").append(cell(model, row, channel)).append('\t')
            .append(cell(model, row, type)).append('\t').append(cell(model, row, count))
            .append('\n');
      }
      return text.toString();
    }
    return null;
  }

  private static JTable findChannelTable(Component component) {
    if (component instanceof JTable) {
      TableModel model = ((JTable) component).getModel();
      if (column(model, "Channel") >= 0 && column(model, "Type") >= 0
          && column(model, "Num Msgs") >= 0) {
        return (JTable) component;
      }
    }
    if (component instanceof Container) {
      for (Component child : ((Container) component).getComponents()) {
        JTable found = findChannelTable(child);
        if (found != null) return found;
      }
    }
    return null;
  }

  private static int column(TableModel model, String name) {
    for (int i = 0; i < model.getColumnCount(); ++i) {
      if (name.equals(model.getColumnName(i))) return i;
    }
    return -1;
  }

  private static String cell(TableModel model, int row, int column) {
    Object value = model.getValueAt(row, column);
    return value == null ? "" : value.toString().trim().replace('\t', ' ').replace('\n', ' ');
  }
}

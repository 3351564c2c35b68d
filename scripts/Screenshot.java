import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.io.File;
import javax.imageio.ImageIO;

/**
 * Takes a screenshot of the whole (X) display: moves the mouse to (x, y) first, so that the
 * viewer's hover line shows, then writes a PNG. Usage: java scripts/Screenshot.java OUT.png [X Y].
 */
public class Screenshot {
    public static void main(String[] a) throws Exception {
        Robot r = new Robot();
        if (a.length >= 3) {
            r.mouseMove(Integer.parseInt(a[1]), Integer.parseInt(a[2]));
            r.delay(300);
            r.mouseMove(Integer.parseInt(a[1]) + 2, Integer.parseInt(a[2]) + 1);
            r.delay(700);
        }
        Rectangle screen = new Rectangle(Toolkit.getDefaultToolkit().getScreenSize());
        ImageIO.write(r.createScreenCapture(screen), "png", new File(a[0]));
        System.out.println("wrote " + a[0] + " (" + screen.width + "x" + screen.height + ")");
    }
}

package org.robolanes.robotclass.parser;

import org.antlr.runtime.CharStream;
import org.eclipse.xtext.nodemodel.impl.NodeModelBuilder;
import org.eclipse.xtext.parser.IParseResult;
import org.robolanes.robotclass.parser.antlr.RobotClassParser;

/** The generated parser, refusing text past the {@link InputLimits}. */
public class BoundedRobotClassParser extends RobotClassParser {

	@Override
	protected IParseResult doParse(String ruleName, CharStream in, NodeModelBuilder builder, int initialLookAhead) {
		return InputLimits.parseWithin(in, builder, () -> super.doParse(ruleName, in, builder, initialLookAhead));
	}
}
